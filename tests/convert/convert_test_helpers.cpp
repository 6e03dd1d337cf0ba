#include "tests/convert/convert_test_helpers.h"

#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "runner/common/error.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;

namespace slamperf::convert::test {

const dataset::SensorDesc* sensor_named(const dataset::Container& c, const std::string& name) {
  for (const auto& s : c.sensors())
    if (s.name == name) return &s;
  ADD_FAILURE() << "container has no sensor '" << name << "'";
  return nullptr;
}

std::vector<int64_t> timestamps_of(const dataset::Container& c, const std::string& name) {
  std::vector<int64_t> stamps;
  const auto* s = sensor_named(c, name);
  if (!s) return stamps;
  for (uint32_t index : c.frames_of(s->id)) stamps.push_back(c.frame(index).timestamp_ns);
  return stamps;
}

std::vector<uint8_t> payload_of(const dataset::Container& c, const std::string& name, size_t nth) {
  const auto* s = sensor_named(c, name);
  if (!s) return {};
  auto indices = c.frames_of(s->id);
  if (nth >= indices.size()) {
    ADD_FAILURE() << name << " has no frame " << nth;
    return {};
  }
  std::vector<uint8_t> scratch;
  auto span = c.read(indices[nth], scratch);
  return {span.begin(), span.end()};
}

std::vector<uint8_t> reference_pixels(const fs::path& file, dataset::PixelFormat format) {
  cv::Mat m = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  EXPECT_FALSE(m.empty()) << file;
  if (format == dataset::PixelFormat::Rgb8) cv::cvtColor(m, m, cv::COLOR_BGR2RGB);
  m = m.clone();  // continuous
  return {m.data, m.data + m.total() * m.elemSize()};
}

ConvertOptions collecting_options(std::vector<std::string>& warnings) {
  ConvertOptions o;
  o.warn = [&warnings](const std::string& line) { warnings.push_back(line); };
  return o;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

fs::path tum_color_png() {
  return slamperf::test::shared_data() / "tum_single_frame/examples/test_data/RGBD/other_formats/TUM_color.png";
}
fs::path tum_depth_png() {
  return slamperf::test::shared_data() / "tum_single_frame/examples/test_data/RGBD/other_formats/TUM_depth.png";
}

}  // namespace slamperf::convert::test
