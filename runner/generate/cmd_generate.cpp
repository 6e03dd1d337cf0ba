// `slamperf generate -o <file> [...]`: render the synthetic room into one container.
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/generate/generator.h"

namespace po = boost::program_options;

namespace {

// "WxH" -> width, height; intrinsics follow so the field of view stays that of 640x480 @ 525.
void apply_size(const std::string& text, slamperf::generate::GeneratorOptions& o) {
  static const std::regex pattern(R"((\d{1,5})x(\d{1,5}))");
  std::smatch m;
  if (!std::regex_match(text, m, pattern))
    throw slamperf::UsageError("--size: expected WxH such as 640x480 (got '" + text + "')");
  o.width = std::stoi(m[1]);
  o.height = std::stoi(m[2]);
  o.fx = 525.0 * o.width / 640.0;
  o.fy = 525.0 * o.height / 480.0;
  o.cx = (o.width - 1) / 2.0;
  o.cy = (o.height - 1) / 2.0;
}

int run_generate(slamperf::cli::Invocation& command) {
  slamperf::generate::GeneratorOptions o;
  std::string output, size = "640x480";
  int64_t seed = 1;
  command.usage("-o <file> [options]");
  command.about("Render the synthetic textured room (5 x 4 x 3 m) to an RGB-D sequence with exact ground truth.");
  command.add_options()
      ("output,o", po::value(&output)->required(), "output container file")
      ("frames", po::value(&o.frames)->default_value(o.frames), "number of camera frames")
      ("trajectory", po::value(&o.trajectory)->default_value(o.trajectory), "sweep (loop-free) or orbit (closes a loop)")
      ("noise", po::value(&o.noise)->default_value(o.noise), "none (exact) or kinect (depth, colour and IMU noise)")
      ("stereo", po::bool_switch(&o.stereo), "add grey stereo cameras cam0 (= rgb pose) and cam1 (+0.11 m along x)")
      ("imu", po::bool_switch(&o.imu), "add a 200 Hz IMU (imu0) consistent with the trajectory")
      ("seed", po::value(&seed)->default_value(seed), "seed for textures and noise")
      ("size", po::value(&size)->default_value(size), "image size WxH (intrinsics scale with it)")
      ("rate", po::value(&o.rate_hz)->default_value(o.rate_hz), "camera frame rate, Hz")
      ("gt-points", po::value(&o.gt_points)->default_value(o.gt_points), "approximate size of the ground-truth point cloud (0: none)")
      ("compression", po::value(&o.compression)->default_value(o.compression), "image compression: none, lz4 or zstd")
      ("level", po::value(&o.compression_level)->default_value(0), "compression level (0: the codec's default)")
      ("threads", po::value(&o.threads)->default_value(0), "render threads (0: all cores)");
  if (!command.parse()) return 0;
  if (seed < 0) throw slamperf::UsageError("--seed must not be negative");
  o.seed = static_cast<uint64_t>(seed);
  apply_size(size, o);
  slamperf::generate::validate(o);

  const auto start = std::chrono::steady_clock::now();
  slamperf::generate::generate_sequence(o, output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double mib = static_cast<double>(std::filesystem::file_size(output)) / (1024.0 * 1024.0);
  std::printf("wrote %s: %d frames %dx%d, trajectory %s, noise %s%s%s, %.1f MiB in %.2f s\n",
              output.c_str(), o.frames, o.width, o.height, o.trajectory.c_str(), o.noise.c_str(),
              o.stereo ? ", stereo" : "", o.imu ? ", imu" : "", mib, seconds);
  return 0;
}

}  // namespace

SLAMPERF_COMMAND("generate", "render a synthetic textured room to an RGB-D(+stereo, IMU) sequence", run_generate);
