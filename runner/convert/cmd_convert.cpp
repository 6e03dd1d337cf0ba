// `slamperf convert <format> ...`: turns a downloaded dataset into one container.
//   tum <dir>, iclnuim <dir> [--ply F], euroc <mav0-dir>, rgbd-folder --color D --depth D ...
// Each format has its own option set (Boost.Program_options: unknown or repeated options are
// errors, order does not matter); the common ones are -o, --compression, --level, --threads.
#include <boost/program_options.hpp>

#include <chrono>
#include <cstdio>
#include <sstream>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/convert/convert_options.h"
#include "runner/convert/euroc_converter.h"
#include "runner/convert/iclnuim_converter.h"
#include "runner/convert/rgbd_folder_converter.h"
#include "runner/convert/tum_converter.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

using slamperf::UsageError;
using namespace slamperf::convert;

// Each format's words, for `slamperf convert --help`.
constexpr const char* kFormatSynopses =
    "arguments of each format:\n"
    "  tum <sequence-dir> [--camera fr1|fr2|fr3|ros] [--max-diff S]\n"
    "  iclnuim <sequence-dir> [--ply model.ply] [--frame-rate HZ]\n"
    "  euroc <mav0-dir>\n"
    "  rgbd-folder --color DIR --depth DIR --intrinsics fx,fy,cx,cy --depth-scale S\n"
    "              [--rate HZ | --timestamps FILE] [--groundtruth FILE [--gt-format tum|kitti|redwood]]";

struct Common {
  std::string output, compression = "lz4";
  int level = 0;
  unsigned threads = 0;
};

void add_common_options(slamperf::cli::Invocation& command, Common& c) {
  command.add_options()
      ("output,o", po::value(&c.output)->required(), "container file to write")
      ("compression", po::value(&c.compression)->default_value("lz4"), "image frames: none|lz4|zstd")
      ("level", po::value(&c.level)->default_value(0), "compression level (0: codec default)")
      ("threads", po::value(&c.threads)->default_value(0), "image decoding threads (0: one per CPU)");
}

ConvertOptions to_options(const Common& c, const slamperf::cli::Args& args) {  // args[0]: the format
  ConvertOptions o;
  try {
    o.image_compression = slamperf::dataset::parse_compression(c.compression);
  } catch (const slamperf::UserError& e) {
    throw UsageError(std::string("--compression: ") + e.what());
  }
  o.compression_level = c.level;
  o.decode_threads = c.threads;
  std::string line = "slamperf convert";
  for (const auto& a : args) line += " " + a;
  o.metadata["command-line"] = line;
  o.metadata["converter"] = "slamperf convert " + args[0];
  return o;
}

void print_summary(const fs::path& out, const ConvertSummary& s, double seconds) {
  std::printf("wrote %s:", out.string().c_str());
  const char* sep = " ";
  for (const auto& [name, count] : s.frames_per_sensor) {
    std::printf("%s%s %llu", sep, name.c_str(), static_cast<unsigned long long>(count));
    sep = ", ";
  }
  std::printf(" frames");
  if (s.skipped_frames > 0) std::printf(" (%llu skipped)", static_cast<unsigned long long>(s.skipped_frames));
  std::printf(" in %.2f s\n", seconds);
}

std::array<double, 4> parse_intrinsics(const std::string& text) {
  std::array<double, 4> v{};
  std::istringstream in(text);
  std::string item;
  size_t n = 0;
  while (std::getline(in, item, ',')) {
    if (n == 4) throw UsageError("--intrinsics '" + text + "': expected 4 values fx,fy,cx,cy");
    try {
      size_t used = 0;
      v[n] = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError("--intrinsics '" + text + "': '" + item + "' is not a number");
    }
    ++n;
  }
  if (n != 4) throw UsageError("--intrinsics '" + text + "': expected 4 values fx,fy,cx,cy");
  return v;
}

void print_summary_since(const std::string& output, const ConvertSummary& summary,
                         std::chrono::steady_clock::time_point start) {
  print_summary(output, summary, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

int convert_help(slamperf::cli::Invocation& command) {
  command.usage("<format> ... -o <file>");
  command.about(kFormatSynopses);
  if (!command.parse()) return 0;
  command.missing_subcommand();
}

// tum, iclnuim and euroc: one dataset directory.
int convert_directory(slamperf::cli::Invocation& command) {
  const std::string format = command.args()[0];
  Common common;
  std::string dir, camera, ply;
  double max_diff = 0.02, frame_rate = 30.0;
  command.usage("<dataset-dir> -o <file> [options]");
  add_common_options(command, common);
  command.positional("input", po::value(&dir)->required(), "dataset directory");
  if (format == "tum")
    command.add_options()("camera", po::value(&camera), "fr1|fr2|fr3|ros (default: from the directory name)")
        ("max-diff", po::value(&max_diff)->default_value(0.02), "RGB/depth association limit in seconds");
  if (format == "iclnuim")
    command.add_options()("ply", po::value(&ply), "ground-truth model (ascii or binary PLY)")
        ("frame-rate", po::value(&frame_rate)->default_value(30.0), "frames per second of the frame indices");
  if (!command.parse()) return 0;
  const auto start = std::chrono::steady_clock::now();
  ConvertOptions o = to_options(common, command.args());
  o.tum_camera = camera;
  o.tum_max_diff_s = max_diff;
  o.iclnuim_ply = ply;
  o.iclnuim_frame_rate_hz = frame_rate;
  ConvertSummary summary;
  if (format == "tum") summary = convert_tum(dir, common.output, o);
  if (format == "iclnuim") summary = convert_iclnuim(dir, common.output, o);
  if (format == "euroc") summary = convert_euroc(dir, common.output, o);
  print_summary_since(common.output, summary, start);
  return 0;
}

int convert_rgbd_folder_command(slamperf::cli::Invocation& command) {
  Common common;
  RgbdFolderInput in;
  std::string color, depth, intrinsics, timestamps, groundtruth, gt_format;
  command.usage("--color DIR --depth DIR --intrinsics fx,fy,cx,cy --depth-scale S -o <file> [options]");
  add_common_options(command, common);
  command.add_options()("color", po::value(&color)->required(), "folder of colour images")
      ("depth", po::value(&depth)->required(), "folder of 16-bit depth images")
      ("intrinsics", po::value(&intrinsics)->required(), "fx,fy,cx,cy in pixels")
      ("depth-scale", po::value(&in.depth_scale)->required(), "raw depth units per metre")
      ("rate", po::value(&in.rate_hz), "frame rate in Hz (default 30)")
      ("timestamps", po::value(&timestamps), "file with one time in seconds per frame")
      ("groundtruth", po::value(&groundtruth), "ground-truth trajectory file")
      ("gt-format", po::value(&gt_format), "tum|kitti|redwood (default: guessed)");
  if (!command.parse()) return 0;
  const auto& vm = command.vm();
  if (vm.count("rate") && vm.count("timestamps")) throw UsageError("--rate and --timestamps exclude each other");
  if (vm.count("gt-format") && !vm.count("groundtruth")) throw UsageError("--gt-format needs --groundtruth");
  const auto start = std::chrono::steady_clock::now();
  const auto k = parse_intrinsics(intrinsics);
  in.fx = k[0], in.fy = k[1], in.cx = k[2], in.cy = k[3];
  in.color_dir = color;
  in.depth_dir = depth;
  in.timestamps_file = timestamps;
  in.groundtruth_file = groundtruth;
  if (!gt_format.empty()) in.groundtruth_format = slamperf::parse_trajectory_format(gt_format);
  const ConvertSummary summary = convert_rgbd_folder(in, common.output, to_options(common, command.args()));
  print_summary_since(common.output, summary, start);
  return 0;
}

}  // namespace

static const slamperf::cli::CommandRegistrar convert_command({
    "convert", "convert a TUM, ICL-NUIM, EuRoC or RGB-D folder dataset to a container", convert_help,
    {{"tum", "a TUM RGB-D sequence folder", convert_directory},
     {"iclnuim", "an ICL-NUIM sequence folder (TUM-compatible layout)", convert_directory},
     {"euroc", "a EuRoC MAV sequence (its mav0 folder)", convert_directory},
     {"rgbd-folder", "folders of colour and depth images with given intrinsics", convert_rgbd_folder_command}},
    "format"});
