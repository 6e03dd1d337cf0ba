// What every ORB extraction back-end shares about the pyramid: the levels' sizes and scales,
// each level's share of the features, the quadtree spreading of a level's FAST corners to that
// share, and a level's keypoint in the finest level's coordinates.
#pragma once

#include "feature_set.h"
#include "quadtree.h"
#include "sparse_config.h"

#include <opencv2/core.hpp>

#include <vector>

namespace slamperf::sparse_orb {

// Keypoints keep this far (pixels of their level) from the level's border, room for the
// descriptor's rotated patch.
inline constexpr int kEdgeThreshold = 19;

class OrbLevels {
 public:
  // Throws std::invalid_argument naming 'levels' when a level would be too small for a patch.
  OrbLevels(const ExtractorConfig& config, int width, int height);

  const ScaleLevels& scales() const { return scales_; }
  int count() const { return scales_.count(); }
  cv::Size size(int level) const { return sizes_[static_cast<size_t>(level)]; }
  // Features wanted at each level (geometric in the level's scale, summing to the total).
  const std::vector<int>& features_per_level() const { return per_level_; }

  // ORB-SLAM2's quadtree spreading of a level's corners (all kEdgeThreshold inside the level)
  // to the level's share; appends to `out`.
  void distribute(int level, const std::vector<cv::KeyPoint>& corners, std::vector<cv::KeyPoint>& out);
  // A keypoint at integer pixel (x, y) of `level` in the finest level's coordinates, with its
  // octave, patch size and angle.
  cv::KeyPoint to_image(const cv::KeyPoint& at_level, int level, float angle) const;

 private:
  ScaleLevels scales_;
  std::vector<cv::Size> sizes_;
  std::vector<int> per_level_;
  Quadtree quadtree_;
};

}  // namespace slamperf::sparse_orb
