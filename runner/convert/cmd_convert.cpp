// `slamperf convert <format> ...`: turns a downloaded dataset into one container.
//   tum <dir>, iclnuim <dir> [--ply F], euroc <mav0-dir>, rgbd-folder --color D --depth D ...
// Each format has its own option set (Boost.Program_options: unknown or repeated options are
// errors, order does not matter); the common ones are -o, --compression, --level, --threads.
#include <boost/program_options.hpp>

#include <chrono>
#include <cstdio>
#include <sstream>

#include "cli/command_registry.h"
#include "common/error.h"
#include "convert/convert_options.h"
#include "convert/euroc_converter.h"
#include "convert/iclnuim_converter.h"
#include "convert/rgbd_folder_converter.h"
#include "convert/tum_converter.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

using slamperf::UsageError;
using namespace slamperf::convert;

constexpr const char* kUsage =
    "usage: slamperf convert <format> ... -o <file>\n"
    "formats:\n"
    "  tum <sequence-dir> [--camera fr1|fr2|fr3|ros] [--max-diff S]\n"
    "  iclnuim <sequence-dir> [--ply model.ply] [--frame-rate HZ]\n"
    "  euroc <mav0-dir>\n"
    "  rgbd-folder --color DIR --depth DIR --intrinsics fx,fy,cx,cy --depth-scale S\n"
    "              [--rate HZ | --timestamps FILE] [--groundtruth FILE [--gt-format tum|kitti|redwood]]\n";

struct Common {
  std::string output, compression = "lz4";
  int level = 0;
  unsigned threads = 0;
};

po::options_description common_options(Common& c) {
  po::options_description d("common options");
  d.add_options()("help,h", "this help")
      ("output,o", po::value(&c.output)->required(), "container file to write")
      ("compression", po::value(&c.compression)->default_value("lz4"), "image frames: none|lz4|zstd")
      ("level", po::value(&c.level)->default_value(0), "compression level (0: codec default)")
      ("threads", po::value(&c.threads)->default_value(0), "image decoding threads (0: one per CPU)");
  return d;
}

// Parses args[1..] (args[1] is the format name, standing in for argv[0]). Returns false after
// printing help.
bool parse(const slamperf::cli::Args& args, const po::options_description& options,
           const po::positional_options_description& positional, po::variables_map& vm) {
  slamperf::cli::Args sub(args.begin() + 1, args.end());
  auto argv = slamperf::cli::to_argv(sub);
  po::store(po::command_line_parser(static_cast<int>(sub.size()), argv.data())
                .options(options)
                .positional(positional)
                .run(),
            vm);
  if (vm.count("help")) {
    std::printf("%s\n%s", kUsage, (std::ostringstream() << options).str().c_str());
    return false;
  }
  po::notify(vm);
  return true;
}

ConvertOptions to_options(const Common& c, const slamperf::cli::Args& args) {
  ConvertOptions o;
  try {
    o.image_compression = slamperf::dataset::parse_compression(c.compression);
  } catch (const slamperf::UserError& e) {
    throw UsageError(std::string("--compression: ") + e.what());
  }
  o.compression_level = c.level;
  o.decode_threads = c.threads;
  std::string line = "slamperf";
  for (const auto& a : args) line += " " + a;
  o.metadata["command-line"] = line;
  o.metadata["converter"] = "slamperf convert " + args[1];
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

int run_convert(const slamperf::cli::Args& args) {
  if (args.size() < 2 || args[1] == "-h" || args[1] == "--help") {
    std::printf("%s", kUsage);
    return args.size() < 2 ? 2 : 0;
  }
  const std::string format = args[1];
  Common common;
  po::options_description options = common_options(common);
  po::positional_options_description positional;
  po::variables_map vm;
  std::string dir;
  const auto start = std::chrono::steady_clock::now();
  ConvertSummary summary;

  if (format == "tum" || format == "iclnuim" || format == "euroc") {
    options.add_options()("input", po::value(&dir)->required(), "dataset directory (positional)");
    positional.add("input", 1);
    std::string camera, ply;
    double max_diff = 0.02, frame_rate = 30.0;
    if (format == "tum")
      options.add_options()("camera", po::value(&camera), "fr1|fr2|fr3|ros (default: from the directory name)")
          ("max-diff", po::value(&max_diff)->default_value(0.02), "RGB/depth association limit in seconds");
    if (format == "iclnuim")
      options.add_options()("ply", po::value(&ply), "ground-truth model (ascii or binary PLY)")
          ("frame-rate", po::value(&frame_rate)->default_value(30.0), "frames per second of the frame indices");
    if (!parse(args, options, positional, vm)) return 0;
    ConvertOptions o = to_options(common, args);
    o.tum_camera = camera;
    o.tum_max_diff_s = max_diff;
    o.iclnuim_ply = ply;
    o.iclnuim_frame_rate_hz = frame_rate;
    if (format == "tum") summary = convert_tum(dir, common.output, o);
    if (format == "iclnuim") summary = convert_iclnuim(dir, common.output, o);
    if (format == "euroc") summary = convert_euroc(dir, common.output, o);
  } else if (format == "rgbd-folder") {
    RgbdFolderInput in;
    std::string color, depth, intrinsics, timestamps, groundtruth, gt_format;
    options.add_options()("color", po::value(&color)->required(), "folder of colour images")
        ("depth", po::value(&depth)->required(), "folder of 16-bit depth images")
        ("intrinsics", po::value(&intrinsics)->required(), "fx,fy,cx,cy in pixels")
        ("depth-scale", po::value(&in.depth_scale)->required(), "raw depth units per metre")
        ("rate", po::value(&in.rate_hz), "frame rate in Hz (default 30)")
        ("timestamps", po::value(&timestamps), "file with one time in seconds per frame")
        ("groundtruth", po::value(&groundtruth), "ground-truth trajectory file")
        ("gt-format", po::value(&gt_format), "tum|kitti|redwood (default: guessed)");
    if (!parse(args, options, positional, vm)) return 0;
    if (vm.count("rate") && vm.count("timestamps")) throw UsageError("--rate and --timestamps exclude each other");
    if (vm.count("gt-format") && !vm.count("groundtruth")) throw UsageError("--gt-format needs --groundtruth");
    const auto k = parse_intrinsics(intrinsics);
    in.fx = k[0], in.fy = k[1], in.cx = k[2], in.cy = k[3];
    in.color_dir = color;
    in.depth_dir = depth;
    in.timestamps_file = timestamps;
    in.groundtruth_file = groundtruth;
    if (!gt_format.empty()) in.groundtruth_format = slamperf::parse_trajectory_format(gt_format);
    summary = convert_rgbd_folder(in, common.output, to_options(common, args));
  } else {
    throw UsageError("unknown format '" + format + "' (tum, iclnuim, euroc, rgbd-folder)");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_summary(common.output, summary, seconds);
  return 0;
}

}  // namespace

SLAMPERF_COMMAND("convert", "convert a TUM, ICL-NUIM, EuRoC or RGB-D folder dataset to a container", run_convert);
