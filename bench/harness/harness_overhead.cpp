// Harness overhead of `slamperf run`: the no-op test plugin over 10,000 frames of 640x480
// RGB-D. Reports the runner's time per frame outside the plugin (goal <= 20 us) and the
// runner's heap allocations per frame in steady state (goal 0), next to a baseline measured in
// the same run: a bare loop calling the same plugin directly, with nothing but two clock reads.
//
// Usage: bench_harness_overhead [frames]   (needs the slamperf executable and test-noop built)
#include <dlfcn.h>
#include <time.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <slamperf/plugin.h>

#include "runner/dataset/container.h"

namespace fs = std::filesystem;

namespace {

int64_t now_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

void write_sequence(const fs::path& path, int frames) {
  using namespace slamperf::dataset;
  WriterOptions options;
  options.compression = Compression::Lz4;  // keeps 10,000 frames of 640x480 RGB-D small on disk
  ContainerWriter writer(path, options);
  SensorDesc rgb;
  rgb.type = SensorType::Rgb;
  rgb.name = "rgb";
  rgb.rate_hz = 30;
  rgb.camera = {640, 480, PixelFormat::Rgb8, 525, 525, 319.5, 239.5, Distortion::None, {}, 0};
  SensorDesc depth = rgb;
  depth.type = SensorType::Depth;
  depth.name = "depth";
  depth.camera.pixel_format = PixelFormat::DepthU16;
  depth.camera.depth_scale = 5000;
  uint16_t rgb_id = writer.add_sensor(rgb), depth_id = writer.add_sensor(depth);
  std::vector<uint8_t> rgb_pixels(640 * 480 * 3), depth_pixels(640 * 480 * 2);
  for (int i = 0; i < frames; ++i) {
    rgb_pixels[static_cast<size_t>(i) % rgb_pixels.size()] = static_cast<uint8_t>(i);
    int64_t t = static_cast<int64_t>(i) * 33333333;
    writer.add_frame(rgb_id, t, rgb_pixels);
    writer.add_frame(depth_id, t, depth_pixels);
  }
  writer.finish();
}

// The irreducible cost: the same plugin calls and two clock reads per frame, no runner.
double bare_loop_us_per_frame(const fs::path& plugin, int frames) {
  void* handle = dlopen(plugin.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    std::fprintf(stderr, "bench: %s\n", dlerror());
    std::exit(1);
  }
  auto entry = reinterpret_cast<slamperf_plugin_entry_fn>(dlsym(handle, SLAMPERF_PLUGIN_ENTRY_SYMBOL));
  const slamperf_plugin_descriptor* d = entry();
  slamperf_host host{};  // the no-op plugin uses no host service
  host.struct_size = sizeof host;
  void* instance = d->configure(&host);
  slamperf_sensor_info sensors[2] = {};
  sensors[0].id = 0;
  sensors[1].id = 1;
  d->init(instance, sensors, 2);
  std::vector<uint8_t> pixels(640 * 480 * 3);
  int64_t inside = 0;
  const int64_t start = now_ns();
  for (int i = 0; i < frames; ++i) {
    for (uint32_t s = 0; s < 2; ++s) {
      slamperf_frame f{};
      f.struct_size = sizeof f;
      f.sensor_id = s;
      f.data = pixels.data();
      if (!d->update_frame(instance, &f)) continue;
      slamperf_outputs out{};
      const int64_t t0 = now_ns();
      d->process_once(instance);
      d->update_outputs(instance, &out);
      inside += now_ns() - t0;
    }
  }
  const int64_t total = now_ns() - start;
  d->clean(instance);
  return static_cast<double>(total - inside) / 1e3 / frames;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 10000;
  const fs::path build = SLAMPERF_BENCH_BUILD_DIR;
  const fs::path exe = build / "bin" / "slamperf";
  const fs::path plugin = build / "plugins" / "libtest-noop.so";
  const fs::path work = build / "bench-tmp" / ("harness-" + std::to_string(getpid()));
  fs::create_directories(work);
  const fs::path seq = work / "noop-rgbd.spseq";
  std::printf("harness overhead: test-noop, %d frames of 640x480 RGB-D (lz4)\n", frames);
  write_sequence(seq, frames);

  const std::string cmd = "SLAMPERF_PLUGIN_PATH='" + plugin.parent_path().string() + "' '" + exe.string() +
                          "' run -i '" + seq.string() + "' -a test-noop -o '" + (work / "out").string() + "'";
  const int64_t t0 = now_ns();
  int rc = std::system(cmd.c_str());
  const double wall_s = static_cast<double>(now_ns() - t0) / 1e9;
  if (rc != 0) {
    std::fprintf(stderr, "bench: slamperf run failed (%d)\n", rc);
    return 1;
  }
  std::ifstream in(work / "out" / "summary.json");
  auto summary = nlohmann::json::parse(in);
  const auto& a = summary["algorithms"][0];
  const auto& h = a["harness"];
  const double runner_us = h["outside_plugin_us_per_frame"].get<double>();
  const double waiting_us = h["waiting_for_frames_s"].get<double>() * 1e6 / frames;
  const auto allocs = h["runner_allocations_steady_state"];
  const double bare_us = bare_loop_us_per_frame(plugin, frames);

  std::printf("  frames processed                 %lld (slamperf run took %.1f s)\n",
              static_cast<long long>(a["frames"]["processed"].get<int64_t>()), wall_s);
  std::printf("  runner time outside the plugin   %8.2f us/frame   (goal <= 20)\n", runner_us);
  std::printf("  baseline: bare loop, same plugin %8.2f us/frame   -> runner = %.1fx baseline\n", bare_us,
              bare_us > 0 ? runner_us / bare_us : 0.0);
  std::printf("  waiting for the prefetch thread  %8.2f us/frame   (reading + lz4 + CRC, not counted above)\n",
              waiting_us);
  std::printf("  runner heap allocations, steady  %8s total       (goal 0)\n",
              allocs.is_null() ? "n/a" : std::to_string(allocs.get<uint64_t>()).c_str());
  fs::remove_all(work);
  const bool ok = runner_us <= 20 && !allocs.is_null() && allocs.get<uint64_t>() == 0;
  std::printf("  %s\n", ok ? "goals met" : "GOALS MISSED");
  return ok ? 0 : 1;
}
