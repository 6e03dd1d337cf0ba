// bench_convert: how much a conversion costs on top of decoding the PNGs it contains.
//
// For each input (the EuRoC V1_01 excerpt: 190 grey 752x480 PNGs + IMU + ground truth; a TUM
// sequence of N copies of the real colour/depth pair), on files already in the page cache:
//   decode-1      cv::imread of every PNG, one thread            (baseline)
//   decode-N      the same on N threads (what the converter's pool can reach at best)
//   convert-lz4   `slamperf convert` with the default lz4 compression, N decode threads
//   convert-none  the same without compression
// Each is the best of --repeat runs. Ratios are against decode-N (same parallelism) and
// decode-1. Goal: conversion within 1.2x of bare PNG decoding.
#include <boost/program_options.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>
#include <vector>

#include <unistd.h>

#include "runner/common/error.h"
#include "runner/convert/euroc_converter.h"
#include "runner/convert/tum_converter.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;
using namespace slamperf::convert;

namespace {

double best_seconds(int repeat, const std::function<void()>& work) {
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    work();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

// Decodes every file (IMREAD_UNCHANGED) on `threads` threads; returns decoded pixel bytes.
uint64_t decode_all(const std::vector<fs::path>& files, unsigned threads) {
  std::atomic<size_t> next{0};
  std::atomic<uint64_t> bytes{0};
  std::atomic<bool> failed{false};
  auto worker = [&] {
    for (size_t i = next++; i < files.size(); i = next++) {
      cv::Mat m = cv::imread(files[i].string(), cv::IMREAD_UNCHANGED);
      if (m.empty()) failed = true;
      bytes += m.total() * m.elemSize();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failed) throw std::runtime_error("a PNG could not be decoded");
  return bytes;
}

void warm_page_cache(const std::vector<fs::path>& files) {
  std::vector<char> buf(1 << 20);
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
    }
  }
}

struct Row {
  const char* name;
  double seconds;
};

void report(const char* input, size_t frames, uint64_t pixel_bytes, const std::vector<Row>& rows) {
  const double decode_1 = rows[0].seconds, decode_n = rows[1].seconds;
  std::printf("\n%s: %zu images, %.1f MB decoded pixels\n", input, frames, pixel_bytes / 1e6);
  std::printf("  %-13s %10s %10s %10s %12s %12s\n", "step", "seconds", "frames/s", "MB/s", "vs decode-N", "vs decode-1");
  for (const Row& r : rows)
    std::printf("  %-13s %10.4f %10.1f %10.1f %11.2fx %11.2fx\n", r.name, r.seconds, frames / r.seconds,
                pixel_bytes / 1e6 / r.seconds, r.seconds / decode_n, r.seconds / decode_1);
}

void bench_input(const char* name, const std::vector<fs::path>& pngs, unsigned threads, int repeat,
                 const std::function<void(const fs::path&, const ConvertOptions&)>& convert, const fs::path& out) {
  warm_page_cache(pngs);
  uint64_t pixel_bytes = 0;
  std::vector<Row> rows;
  rows.push_back({"decode-1", best_seconds(repeat, [&] { pixel_bytes = decode_all(pngs, 1); })});
  rows.push_back({"decode-N", best_seconds(repeat, [&] { decode_all(pngs, threads); })});
  ConvertOptions o;
  o.decode_threads = threads;
  o.warn = [](const std::string&) {};  // the EuRoC sample's missing-image warning
  rows.push_back({"convert-lz4", best_seconds(repeat, [&] { convert(out, o); })});
  const auto lz4_size = fs::file_size(out);
  o.image_compression = slamperf::dataset::Compression::None;
  rows.push_back({"convert-none", best_seconds(repeat, [&] { convert(out, o); })});
  report(name, pngs.size(), pixel_bytes, rows);
  std::printf("  container: %.1f MB with lz4, %.1f MB raw\n", lz4_size / 1e6, fs::file_size(out) / 1e6);
}

}  // namespace

int main(int argc, char** argv) try {
  int repeat = 3, tum_frames = 60;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::string data = std::getenv("SLAMPERF_SHARED_DATA") ? std::getenv("SLAMPERF_SHARED_DATA") : SLAMPERF_DEFAULT_SHARED_DATA;
  po::options_description opts("bench_convert options");
  opts.add_options()("help,h", "this help")
      ("repeat", po::value(&repeat)->default_value(3), "runs per step (best is kept)")
      ("tum-frames", po::value(&tum_frames)->default_value(60), "frames of the TUM sequence")
      ("threads", po::value(&threads)->default_value(threads), "decode threads for decode-N and convert")
      ("data", po::value(&data)->default_value(data), "shared sample data directory");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, opts), vm);
  if (vm.count("help")) {
    std::printf("%s", (std::ostringstream() << opts).str().c_str());
    return 0;
  }
  po::notify(vm);
  if (repeat < 1 || tum_frames < 1 || threads < 1) throw slamperf::UsageError("--repeat, --tum-frames, --threads must be >= 1");
  const fs::path mav0 = fs::path(data) / "euroc_micro_v101/mav0";
  const fs::path tum_pair = fs::path(data) / "tum_single_frame/examples/test_data/RGBD/other_formats";
  if (!fs::exists(mav0) || !fs::exists(tum_pair)) {
    std::fprintf(stderr, "bench_convert: sample data not found under %s (set SLAMPERF_SHARED_DATA or --data)\n", data.c_str());
    return 1;
  }
  cv::setNumThreads(1);  // decoding parallelism is ours, not OpenCV's
  const fs::path tmp = fs::temp_directory_path() / ("bench_convert-" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  std::printf("bench_convert: %u decode threads, best of %d runs, %u CPUs online\n", threads, repeat,
              std::thread::hardware_concurrency());

  std::vector<fs::path> euroc_pngs;
  for (const char* cam : {"cam0", "cam1"})
    for (const auto& e : fs::directory_iterator(mav0 / cam / "data")) euroc_pngs.push_back(e.path());
  std::sort(euroc_pngs.begin(), euroc_pngs.end());
  bench_input("EuRoC V1_01 excerpt (cam0+cam1 grey, plus 29120 IMU rows and 2895 GT rows)", euroc_pngs, threads,
              repeat, [&](const fs::path& out, const ConvertOptions& o) { convert_euroc(mav0, out, o); },
              tmp / "euroc.spseq");

  // A TUM sequence of copies of the real pair (distinct files, so the page cache holds each).
  const fs::path seq = tmp / "rgbd_dataset_freiburg3_bench";
  fs::create_directories(seq / "rgb");
  fs::create_directories(seq / "depth");
  std::ofstream rgb_txt(seq / "rgb.txt"), depth_txt(seq / "depth.txt");
  std::vector<fs::path> tum_pngs;
  for (int i = 0; i < tum_frames; ++i) {
    const std::string t = std::to_string(1000 + i / 30.0);
    fs::copy_file(tum_pair / "TUM_color.png", seq / "rgb" / (t + ".png"));
    fs::copy_file(tum_pair / "TUM_depth.png", seq / "depth" / (t + ".png"));
    rgb_txt << t << " rgb/" << t << ".png\n";
    depth_txt << t << " depth/" << t << ".png\n";
    tum_pngs.push_back(seq / "rgb" / (t + ".png"));
    tum_pngs.push_back(seq / "depth" / (t + ".png"));
  }
  rgb_txt.close();
  depth_txt.close();
  bench_input("TUM fr3 pair x N (640x480 colour + 16-bit depth)", tum_pngs, threads, repeat,
              [&](const fs::path& out, const ConvertOptions& o) { convert_tum(seq, out, o); }, tmp / "tum.spseq");
  fs::remove_all(tmp);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_convert: error: %s\n", e.what());
  return 1;
}
