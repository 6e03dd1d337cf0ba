#include "bench/dataset/bench_frames.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>
#include <random>

namespace slamperf::bench {
namespace {

// Rolls every row left by `shift` pixels: same content statistics, different bytes.
std::vector<uint8_t> rolled(const cv::Mat& img, int shift) {
  const size_t row_bytes = img.cols * img.elemSize();
  const size_t cut = (static_cast<size_t>(shift) % static_cast<size_t>(img.cols)) * img.elemSize();
  std::vector<uint8_t> out(row_bytes * static_cast<size_t>(img.rows));
  for (int y = 0; y < img.rows; ++y) {
    const uint8_t* src = img.ptr<uint8_t>(y);
    uint8_t* dst = out.data() + row_bytes * static_cast<size_t>(y);
    std::memcpy(dst, src + cut, row_bytes - cut);
    std::memcpy(dst + row_bytes - cut, src, cut);
  }
  return out;
}

// Smooth gradients + texture + sensor noise, and a depth ramp with holes, at 640x480.
void synthesize(cv::Mat& rgb, cv::Mat& depth) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 3);
  rgb.create(480, 640, CV_8UC3);
  depth.create(480, 640, CV_16UC1);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      const int checker = ((x / 20 + y / 20) % 2) * 60;
      for (int c = 0; c < 3; ++c)
        rgb.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uint8_t>(x / 4 + y / 6 + checker + 30 * c + noise(rng));
      depth.at<uint16_t>(y, x) =
          (x * 7 + y * 13) % 97 == 0 ? 0 : cv::saturate_cast<uint16_t>(5000 + 8 * x + 3 * y + noise(rng) * 4);
    }
}

}  // namespace

BenchFrames make_bench_frames(const std::filesystem::path& tum_dir, int count) {
  BenchFrames out;
  cv::Mat bgr, depth;
  if (!tum_dir.empty()) {
    bgr = cv::imread((tum_dir / "TUM_color.png").string(), cv::IMREAD_COLOR);
    depth = cv::imread((tum_dir / "TUM_depth.png").string(), cv::IMREAD_UNCHANGED);
  }
  cv::Mat rgb;
  if (!bgr.empty() && depth.type() == CV_16UC1 && depth.size() == bgr.size()) {
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    out.source = "real TUM fr3 pair from " + tum_dir.string() + ", rolled by 3 px per frame";
  } else {
    synthesize(rgb, depth);
    out.source = "synthetic textured 640x480 frames (TUM pair not found)";
  }
  for (int k = 0; k < count; ++k) {
    FramePair f;
    f.width = static_cast<uint32_t>(rgb.cols);
    f.height = static_cast<uint32_t>(rgb.rows);
    f.rgb = rolled(rgb, 3 * k);
    f.depth = rolled(depth, 3 * k);
    out.frames.push_back(std::move(f));
  }
  return out;
}

}  // namespace slamperf::bench
