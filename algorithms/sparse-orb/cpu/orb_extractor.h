// ORB extraction on the CPU, ORB-SLAM2's recipe: an image pyramid, FAST run per grid cell of
// every level (falling back to a lower threshold where a cell finds nothing), the detections
// spread by a quadtree to each level's share of the features, then the intensity-centroid
// orientation and a rotated BRIEF descriptor on the smoothed level.
#pragma once

#include "fast_grid.h"
#include "gaussian_blur.h"
#include "feature_set.h"
#include "orb_levels.h"
#include "sparse_config.h"

#include <opencv2/core.hpp>

#include <vector>

namespace slamperf::sparse_orb {

class OrbExtractor final : public FeatureExtractor {
 public:
  OrbExtractor(const ExtractorConfig& config, int width, int height);
  std::string describe() const override;
  void extract(const cv::Mat& grey, Features& out) override;

  const ScaleLevels& levels() const { return levels_.scales(); }
  // Features wanted at each level (geometric in the level's area, summing to the total).
  const std::vector<int>& features_per_level() const { return levels_.features_per_level(); }
  const cv::Mat& level_image(int level) const { return pyramid_[static_cast<size_t>(level)]; }

 private:
  ExtractorConfig config_;
  OrbLevels levels_;
  std::vector<cv::Mat> pyramid_, smoothed_;
  std::vector<FastGrid> fast_;
  Gaussian7 blur_;  // one per level: its score buffers keep their size between frames
  std::vector<cv::KeyPoint> corners_, kept_;
};

}  // namespace slamperf::sparse_orb
