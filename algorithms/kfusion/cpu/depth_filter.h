// kfusion-cpp's preprocessing: depth to metres (every ratio-th pixel) into a copy of the image
// with a replicated border, then SLAMBench's 5x5 bilateral filter over it. The border makes
// every pixel's window a plain 5x5 read (no clamping), and the filter has no branch per tap,
// so it vectorises across the pixels of a row.
#pragma once

#include "kfusion_types.h"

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

 private:
  static constexpr int kR = kBilateralRadius;
  ImageSize size_;
  int padded_width_;
  std::vector<float> padded_;  // size_.padded(kR) metres, border replicated
  float gaussian_[2 * kR + 1];
};

}  // namespace slamperf::kfusion
