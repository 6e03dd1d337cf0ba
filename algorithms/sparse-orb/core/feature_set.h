// What an extraction back-end delivers for one image: keypoints at the finest level's pixel
// coordinates (octave = pyramid level, size = patch size at that level, angle in degrees) and a
// 256-bit rotated BRIEF descriptor per keypoint.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace slamperf::sparse_orb {

using Descriptor = std::array<uint8_t, 32>;

inline int hamming(const Descriptor& a, const Descriptor& b) {
  int d = 0;
  for (size_t i = 0; i < a.size(); i += 8) {
    uint64_t x, y;
    std::memcpy(&x, a.data() + i, 8);
    std::memcpy(&y, b.data() + i, 8);
    d += std::popcount(x ^ y);
  }
  return d;
}

// Per pyramid level: scale against the finest level and the variance of a keypoint's position
// (one pixel at its level, so scale^2 at the finest).
struct ScaleLevels {
  std::vector<double> scale, inv_scale, sigma2, inv_sigma2;
  double log_factor = 0;

  ScaleLevels() = default;
  ScaleLevels(int levels, double factor);
  int count() const { return static_cast<int>(scale.size()); }
};

struct Features {
  std::vector<cv::KeyPoint> keys;
  std::vector<Descriptor> descriptors;
};

// An ORB extraction back-end (CPU; OpenCL later).
class FeatureExtractor {
 public:
  virtual ~FeatureExtractor() = default;
  virtual std::string describe() const = 0;
  // `grey` is CV_8UC1 of the size the back-end was made for.
  virtual void extract(const cv::Mat& grey, Features& out) = 0;
};

}  // namespace slamperf::sparse_orb
