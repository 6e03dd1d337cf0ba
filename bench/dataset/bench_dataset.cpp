// bench_dataset: how fast frames come out of a container, against a memcpy of the same
// bytes measured in the same run, and how well colour and depth compress.
//
// Every variant delivers each frame's raw bytes to a consumer that reads one byte per cache
// line (so zero-copy mmap is charged for its page faults and cache misses like the others).
// Each variant is timed over all frames, best of --repeat passes; the container is reopened
// each pass. Files are freshly written, so they are read from the page cache.
#include <boost/program_options.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "bench/dataset/bench_frames.h"
#include "runner/dataset/container.h"

namespace po = boost::program_options;
namespace ds = slamperf::dataset;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

volatile uint64_t g_sink;  // keeps the consumer's reads alive

uint64_t consume(std::span<const uint8_t> bytes) {
  uint64_t sum = 0;
  for (size_t i = 0; i < bytes.size(); i += 64) sum += bytes[i];
  return sum;
}

struct Variant {
  std::string name;
  std::function<uint64_t()> pass;  // delivers every frame once, returns raw bytes delivered
};

struct Result {
  std::string name;
  double seconds;       // CPU time of this thread (user + system, page faults included)
  double wall_seconds;  // for reference; inflated when other processes compete for the cores
  uint64_t bytes;
};

// The machine is shared (2 cores, parallel builds): CPU time of the reading thread is the
// stable measure; wall time is shown next to it.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

ds::SensorDesc camera(ds::SensorType type, const slamperf::bench::FramePair& f) {
  ds::SensorDesc s;
  s.type = type;
  s.name = type == ds::SensorType::Rgb ? "rgb" : "depth";
  s.rate_hz = 30;
  s.camera.width = f.width;
  s.camera.height = f.height;
  s.camera.pixel_format = type == ds::SensorType::Rgb ? ds::PixelFormat::Rgb8 : ds::PixelFormat::DepthU16;
  s.camera.fx = 535.4;
  s.camera.fy = 539.2;
  s.camera.cx = 320.1;
  s.camera.cy = 247.6;
  if (type == ds::SensorType::Depth) s.camera.depth_scale = 5000;
  return s;
}

double write_container(const fs::path& path, const slamperf::bench::BenchFrames& frames, ds::WriterOptions options) {
  const auto t0 = Clock::now();
  ds::ContainerWriter w(path, options);
  const auto rgb = w.add_sensor(camera(ds::SensorType::Rgb, frames.frames[0]));
  const auto depth = w.add_sensor(camera(ds::SensorType::Depth, frames.frames[0]));
  for (size_t k = 0; k < frames.frames.size(); ++k) {
    const int64_t t = 1'000'000'000 + static_cast<int64_t>(k) * 33'333'333;
    w.add_frame(rgb, t, frames.frames[k].rgb);
    w.add_frame(depth, t + 1000, frames.frames[k].depth);
  }
  w.finish();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

Result best_of(const Variant& v, int repeat) {
  Result r{v.name, 1e30, 1e30, 0};
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_seconds();
    r.bytes = v.pass();
    r.seconds = std::min(r.seconds, thread_cpu_seconds() - c0);
    r.wall_seconds = std::min(r.wall_seconds, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return r;
}

Variant container_variant(const std::string& name, fs::path path, ds::ReadMode mode, bool checked) {
  return {name, [path, mode, checked] {
            auto c = ds::Container::open(path, mode);
            std::vector<uint8_t> scratch;
            uint64_t bytes = 0, sum = 0;
            for (size_t i = 0; i < c.frame_count(); ++i) {
              auto p = checked ? c.read(i, scratch) : c.read_unchecked(i, scratch);
              sum += consume(p);
              bytes += p.size();
            }
            g_sink = sum;
            return bytes;
          }};
}

// Compressed size ratio (raw / stored) of one sensor.
double size_ratio(const fs::path& path, const std::string& sensor) {
  auto c = ds::Container::open(path);
  uint64_t raw = 0, stored = 0;
  for (const auto& s : c.sensors())
    if (s.name == sensor)
      for (uint32_t i : c.frames_of(s.id)) {
        raw += c.frame(i).raw_size;
        stored += c.frame(i).stored_size;
      }
  return stored ? static_cast<double>(raw) / static_cast<double>(stored) : 0;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 60, repeat = 3;
  std::string data, dir;
  po::options_description options("bench_dataset [--frames N] [--repeat R] [--data DIR] [--dir DIR]");
  options.add_options()("help,h", "show this help")("frames", po::value(&frames)->default_value(60), "frame pairs")(
      "repeat", po::value(&repeat)->default_value(3), "passes per variant (best is kept)")(
      "data", po::value(&data)->default_value(SLAMPERF_DEFAULT_SHARED_DATA), "shared data dir (TUM pair inside)")(
      "dir", po::value(&dir)->default_value(""), "where to write the containers (default: a temp dir)");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, options), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::fprintf(stderr, "bench_dataset: error: %s\n", e.what());
    return 2;
  }
  if (vm.count("help")) {
    std::cout << options << "\n";
    return 0;
  }
  if (frames < 1 || repeat < 1) {
    std::fprintf(stderr, "bench_dataset: error: --frames and --repeat must be >= 1\n");
    return 2;
  }

  const fs::path work = dir.empty() ? fs::temp_directory_path() / ("bench_dataset." + std::to_string(::getpid())) : fs::path(dir);
  fs::create_directories(work);
  const auto input = slamperf::bench::make_bench_frames(
      fs::path(data) / "tum_single_frame/examples/test_data/RGBD/other_formats", frames);
  std::printf("frames: %d colour + %d depth, %ux%u (%s)\n", frames, frames, input.frames[0].width,
              input.frames[0].height, input.source.c_str());

  struct Codec {
    const char* name;
    ds::WriterOptions options;
  };
  const std::vector<Codec> codecs = {{"raw", {ds::Compression::None, 0}},
                                     {"lz4", {ds::Compression::Lz4, 0}},
                                     {"zstd-1", {ds::Compression::Zstd, 1}},
                                     {"zstd-3", {ds::Compression::Zstd, 3}}};
  std::printf("\n%-8s %10s %10s %12s %12s\n", "codec", "write s", "file MB", "rgb ratio", "depth ratio");
  for (const Codec& c : codecs) {
    const fs::path p = work / (std::string(c.name) + ".spseq");
    const double seconds = write_container(p, input, c.options);
    std::printf("%-8s %10.3f %10.1f %12.2f %12.2f\n", c.name, seconds, static_cast<double>(fs::file_size(p)) / 1e6,
                size_ratio(p, "rgb"), size_ratio(p, "depth"));
  }

  // Baseline: memcpy of the same raw bytes from RAM to a frame buffer, then the same consumer.
  std::vector<std::vector<uint8_t>> raw;
  for (const auto& f : input.frames) {
    raw.push_back(f.rgb);
    raw.push_back(f.depth);
  }
  std::vector<uint8_t> buffer(std::max(raw[0].size(), raw[1].size()));
  std::vector<Variant> variants = {
      {"memcpy (baseline)", [&] {
         uint64_t bytes = 0, sum = 0;
         for (const auto& r : raw) {
           std::memcpy(buffer.data(), r.data(), r.size());
           sum += consume(std::span(buffer.data(), r.size()));
           bytes += r.size();
         }
         g_sink = sum;
         return bytes;
       }},
      container_variant("raw mmap zero-copy", work / "raw.spseq", ds::ReadMode::Mmap, false),
      container_variant("raw mmap +crc", work / "raw.spseq", ds::ReadMode::Mmap, true),
      container_variant("raw pread", work / "raw.spseq", ds::ReadMode::Stream, false),
      container_variant("raw pread +crc", work / "raw.spseq", ds::ReadMode::Stream, true),
  };
  for (const char* codec : {"lz4", "zstd-1", "zstd-3"}) {
    variants.push_back(container_variant(std::string(codec) + " mmap", work / (std::string(codec) + ".spseq"),
                                         ds::ReadMode::Mmap, false));
    variants.push_back(container_variant(std::string(codec) + " mmap +crc", work / (std::string(codec) + ".spseq"),
                                         ds::ReadMode::Mmap, true));
    variants.push_back(container_variant(std::string(codec) + " pread +crc", work / (std::string(codec) + ".spseq"),
                                         ds::ReadMode::Stream, true));
  }
  std::vector<Result> results;
  for (const Variant& v : variants) results.push_back(best_of(v, repeat));

  const double base = results[0].seconds;
  // Compressed rows are compared with the raw row of the same mode and check.
  auto raw_row = [&](const std::string& name) -> double {
    if (name.rfind("raw", 0) == 0 || name.rfind("memcpy", 0) == 0) return 0;
    const bool pread = name.find("pread") != std::string::npos, crc = name.find("+crc") != std::string::npos;
    const std::string twin = std::string("raw ") + (pread ? "pread" : "mmap") + (crc ? " +crc" : pread ? "" : " zero-copy");
    for (const Result& r : results)
      if (r.name == twin) return r.seconds;
    return 0;
  };
  std::printf("\n%-22s %10s %10s %10s %10s %12s\n", "read variant", "frames/s", "MB/s", "wall MB/s", "x memcpy",
              "x raw same mode");
  for (const Result& r : results) {
    const double fps = static_cast<double>(raw.size()) / r.seconds;
    std::printf("%-22s %10.0f %10.0f %10.0f %10.2f %12.2f\n", r.name.c_str(), fps,
                static_cast<double>(r.bytes) / r.seconds / 1e6, static_cast<double>(r.bytes) / r.wall_seconds / 1e6,
                base / r.seconds, raw_row(r.name) / r.seconds);
  }
  std::printf("\nframes/s and MB/s from the reading thread's CPU time (best of %d passes); x memcpy and\n"
              "x raw same mode: throughput relative to memcpy and to the raw container read the same way\n"
              "(> 1 is faster; 0 where it does not apply).\n", repeat);
  if (dir.empty()) fs::remove_all(work);
  return 0;
}
