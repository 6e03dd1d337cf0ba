// kfusion-cpp's preprocessing: depth to metres (every ratio-th pixel) into a copy of the image
// with a replicated border, then SLAMBench's 5x5 bilateral filter over it. The border makes
// every pixel's window a plain 5x5 read (no clamping), and the filter has no branch per tap,
// so it vectorises across the pixels of a row. A pixel pair's range weight is computed once, for
// the later pixel's tap and the earlier one's mirror tap (its exp was three quarters of the time).
#pragma once

#include "kfusion_types.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace slamperf::kfusion {

class DepthFilter {
 public:
  explicit DepthFilter(ImageSize size);
  // Converts the raw depth and filters it into `out` (size.pixels() floats; 0 where the pixel
  // has no depth). Returns the largest depth in metres before filtering.
  float run(const uint16_t* raw, size_t stride, int ratio, float metres_per_unit, float* out);

  // Each pixel pair's range weight computed once (kfusion_types.h).
  static constexpr int kForward = kBilateralForwardTaps;
  static constexpr int kWeightRows = kBilateralWeightRows;

 private:
  static constexpr int kR = kBilateralRadius;
  ImageSize size_;
  int padded_width_;
  int threads_;                // OpenMP threads with a ring of weights each
  std::vector<float> padded_;  // size_.padded(kR) metres, border replicated
  std::vector<float> ones_;    // the centre tap's range weight, exp(0) = 1, for every column
  std::vector<float> weights_;  // per thread kWeightRows rows of kForward padded rows of range weights
  std::array<float, 2 * kR + 1> gaussian_;  // bilateral_spatial_weights()
};

}  // namespace slamperf::kfusion
