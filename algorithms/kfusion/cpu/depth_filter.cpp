#include "depth_filter.h"

#include "exp_negative.h"
#include "simd_clones.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace slamperf::kfusion {

namespace {

constexpr int kR = kBilateralRadius;
constexpr int kTaps = 2 * kR + 1;

// One row of the filter. `centre` is the row's first pixel in the padded image. A tap without
// depth gets weight 0 (adding 0 leaves the sums exactly as skipping it would), and the taps
// are added in the same order for every pixel.
KFUSION_SIMD_CLONES
void filter_row(const float* __restrict centre, int padded_width, int width, const float* __restrict gaussian,
                float* __restrict out) {
  const float inv_2ed2 = 1.0f / (2 * kBilateralDelta * kBilateralDelta);
#pragma omp simd
  for (int x = 0; x < width; ++x) {
    const float c = centre[x];
    float sum = 0, t = 0;
    // Unrolled before the vectoriser runs: the loop it vectorises is the one over x.
#pragma GCC unroll 5
    for (int dy = -kR; dy <= kR; ++dy) {
      const float* row = centre + dy * padded_width + x;
      const float gy = gaussian[dy + kR];
#pragma GCC unroll 5
      for (int dx = -kR; dx <= kR; ++dx) {
        const float v = row[dx];
        const float d = v - c;
        const float weight = gy * gaussian[dx + kR] * exp_negative(-d * d * inv_2ed2);
        // A factor, not a select: GCC would move the weight's computation under a branch.
        const float w = weight * (v > 0 ? 1.0f : 0.0f);
        sum += w * v;
        t += w;
      }
    }
    out[x] = c > 0 ? sum / t : 0.0f;
  }
}

}  // namespace

DepthFilter::DepthFilter(ImageSize size)
    : size_(size), padded_width_(size.padded(kR).width), padded_(size.padded(kR).pixels()) {
  for (int i = 0; i < kTaps; ++i) {
    const float x = static_cast<float>(i - kR);
    gaussian_[i] = std::exp(-(x * x) / (2 * 4.0f * 4.0f));  // SLAMBench's gaussian_delta = 4
  }
}

float DepthFilter::run(const uint16_t* raw, size_t stride, int ratio, float metres_per_unit, float* out) {
  const int W = size_.width, H = size_.height, PW = padded_width_;
  float* padded = padded_.data();
  auto padded_row = [&](int y) { return padded + static_cast<size_t>(y + kR) * static_cast<size_t>(PW); };
  float max_depth = 0;
#pragma omp parallel for reduction(max : max_depth) schedule(dynamic, 16)
  for (int y = 0; y < H; ++y) {
    const uint16_t* in = raw + static_cast<size_t>(y * ratio) * stride;
    float* row = padded_row(y);
    for (int x = 0; x < W; ++x) {
      row[x + kR] = static_cast<float>(in[x * ratio]) * metres_per_unit;
      max_depth = std::max(max_depth, row[x + kR]);
    }
    for (int i = 0; i < kR; ++i) {  // the border replicates the edge pixels (clamped reads)
      row[i] = row[kR];
      row[kR + W + i] = row[kR + W - 1];
    }
  }
  for (int i = 1; i <= kR; ++i) {
    std::memcpy(padded_row(-i), padded_row(0), static_cast<size_t>(PW) * sizeof(float));
    std::memcpy(padded_row(H - 1 + i), padded_row(H - 1), static_cast<size_t>(PW) * sizeof(float));
  }
#pragma omp parallel for schedule(dynamic, 8)
  for (int y = 0; y < H; ++y)
    filter_row(padded_row(y) + kR, PW, W, gaussian_, out + static_cast<size_t>(y) * static_cast<size_t>(W));
  return max_depth;
}

}  // namespace slamperf::kfusion
