// Stereo correspondences of a rectified pair, ORB-SLAM2's way: each left feature's best
// descriptor match among the right features on its row band (within a level of its own, at a
// disparity in [0, max]), refined by a sum-of-absolute-differences search of an 11x11 patch
// along the row at the feature's pyramid level and a parabola through the best three costs;
// matches whose patch cost exceeds 2.1 x the median are dropped as the ones most likely wrong.
#pragma once

#include "camera.h"
#include "feature_set.h"
#include "frame.h"

#include <opencv2/core.hpp>

#include <vector>

namespace slamperf::sparse_orb {

struct StereoMatchSettings {
  int max_distance = 75;      // Hamming distance of an accepted descriptor match
  double max_disparity = 0;   // px; 0: the focal length (depth down to one baseline)
};

class StereoMatcher {
 public:
  StereoMatcher(const StereoMatchSettings& settings, const Camera& rectified, const ScaleLevels& levels);

  // Sets frame.depth and frame.u_right of the left features (frame.points: rectified pixels)
  // from the right image's features; `left` and `right` are the rectified grey images the
  // features were extracted from. Returns the number of features with a depth.
  int match(const Features& right_features, const cv::Mat& left, const cv::Mat& right, Frame& frame);

 private:
  void build_pyramid(const cv::Mat& image, std::vector<cv::Mat>& pyramid) const;

  StereoMatchSettings settings_;
  Camera camera_;
  ScaleLevels levels_;
  double max_disparity_;
  std::vector<cv::Mat> left_pyramid_, right_pyramid_;
  std::vector<std::vector<int>> rows_;  // right features whose row band covers each row
  std::vector<std::pair<int, int>> costs_;  // (patch cost, left feature) of the matches made
};

}  // namespace slamperf::sparse_orb
