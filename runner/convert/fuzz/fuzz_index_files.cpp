// libFuzzer entry: any byte string, read as each index file format (TUM rgb.txt-style lists
// and trajectories, EuRoC data.csv, KITTI poses, Redwood .log), must parse or be refused with
// a UserError. Any other exception, sanitizer report or abort is a bug. The readers take a
// path, so the input goes through one file in the temporary directory.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "runner/common/error.h"
#include "runner/convert/text_table.h"
#include "runner/trajectory/trajectory_io.h"

namespace fs = std::filesystem;

namespace {

// A plain buffer, not a static path: the atexit handler runs after static destructors.
char g_input[256];

const char* input_file() {
  if (g_input[0] == '\0') {
    const fs::path dir = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    const std::string name = (dir / ("slamperf-fuzz-index-" + std::to_string(::getpid()))).string();
    std::snprintf(g_input, sizeof g_input, "%s", name.c_str());
    std::atexit([] { std::remove(g_input); });
  }
  return g_input;
}

template <typename F>
void refused_or_parsed(F&& parse) {
  try {
    parse();
  } catch (const slamperf::UserError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace cv = slamperf::convert;
  const fs::path file = input_file();
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) std::abort();

  for (auto separator : {cv::FieldSeparator::Whitespace, cv::FieldSeparator::Comma})
    refused_or_parsed([&] {
      for (const cv::TextRow& row : cv::read_text_table(file, separator))
        for (const std::string& field : row.fields) {
          refused_or_parsed([&] { cv::parse_seconds_to_ns(field, file, row.line); });
          refused_or_parsed([&] { cv::parse_ns(field, file, row.line); });
          refused_or_parsed([&] { cv::parse_double(field, file, row.line); });
        }
    });
  for (auto format : {slamperf::TrajectoryFormat::Tum, slamperf::TrajectoryFormat::Euroc,
                      slamperf::TrajectoryFormat::Kitti, slamperf::TrajectoryFormat::RedwoodLog})
    refused_or_parsed([&] {
      const slamperf::Trajectory t = slamperf::read_trajectory(file, format);
      if (t.stamps_ns.size() != t.poses.size()) std::abort();
      (void)slamperf::stamp_order_warning(t, file);
    });
  refused_or_parsed([&] { (void)slamperf::guess_trajectory_format(file); });
  return 0;
}
