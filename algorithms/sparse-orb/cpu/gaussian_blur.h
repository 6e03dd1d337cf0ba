// The 7x7 Gaussian (sigma 2) that smooths each pyramid level before its descriptors, computed
// exactly as OpenCV's 8-bit cv::GaussianBlur computes it: 8-bit fixed-point weights summing to
// 256, the rows first into 16 bits, then the columns, rounded; borders reflected
// (BORDER_REFLECT_101). Own loops because cv::GaussianBlur builds its kernel on every call (a
// few heap allocations per level and frame); this one allocates only when an image grows.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace slamperf::sparse_orb {

// OpenCV's weights for this blur, read once from its own blur of a bright line.
const std::array<int, 7>& gaussian7_weights();

class Gaussian7 {
 public:
  // `dst` gets the size of `src` (CV_8UC1, not `src` itself).
  void apply(const cv::Mat& src, cv::Mat& dst);

 private:
  std::vector<uint16_t> rows_;  // the row pass
};

}  // namespace slamperf::sparse_orb
