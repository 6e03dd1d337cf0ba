// One tracked image: its features (undistorted), the depth and right-image coordinate of those
// that have one (stereo, or RGB-D as virtual stereo), the map points they are matched to, and
// a grid over the image for searching features near a projected position.
#pragma once

#include "camera.h"
#include "feature_set.h"
#include "map.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace slamperf::sparse_orb {

class Frame {
 public:
  int64_t timestamp_ns = 0;
  Features features;                   // keypoints as detected (distorted pixels)
  std::vector<cv::Point2f> points;     // the same, pinhole
  std::vector<float> depth;            // metres; <= 0: none
  std::vector<float> u_right;          // right-image column; < 0: none
  std::vector<int> map_point;          // index into the map; -1: none
  std::vector<uint8_t> outlier;        // rejected by the last pose optimisation
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();  // world to camera

  size_t size() const { return points.size(); }
  bool has_depth(size_t i) const { return depth[i] > 0; }

  // Fills the search grid (call once points are set) and resets the matches.
  void index(const Camera& camera);
  // Features whose pinhole position lies within `radius` of (u, v), at levels [min_level, max_level].
  void features_in_area(double u, double v, double radius, int min_level, int max_level, std::vector<int>& out) const;

 private:
  static constexpr int kCell = 10;  // grid cell, pixels
  int grid_cols_ = 0, grid_rows_ = 0;
  // The features of cell c are cell_items_[cell_start_[c] .. cell_start_[c + 1]), in index
  // order: flat arrays that keep their capacity from frame to frame (no allocation per cell).
  std::vector<int> cell_start_, cell_items_, feature_cell_, cursor_;
};

// RGB-D as virtual stereo: each feature's depth read (at its detected pixel, where the depth image
// is registered) from `depth` (CV_16UC1, raw units) and its right coordinate u_R = u - bf / d.
void attach_depth(Frame& frame, const Camera& camera, const cv::Mat& depth, double metres_per_unit);

// Where feature i of `frame` was seen, as a keyframe records it for local BA.
inline KeyPointObservation observed_at(const Frame& frame, size_t i) {
  return {frame.points[i].x, frame.points[i].y, frame.u_right[i], frame.features.keys[i].octave};
}

}  // namespace slamperf::sparse_orb
