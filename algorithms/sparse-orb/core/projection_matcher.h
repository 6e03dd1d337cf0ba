// Matching map points to a frame's features by projection: a point is projected with the
// frame's (predicted) pose, and the feature with the closest descriptor within a radius around
// it (scaled to the expected pyramid level) is taken, when close enough in Hamming distance.
#pragma once

#include "camera.h"
#include "frame.h"
#include "map.h"
#include "sparse_config.h"

#include <vector>

namespace slamperf::sparse_orb {

class ProjectionMatcher {
 public:
  ProjectionMatcher(const TrackingConfig& config, const Camera& camera, const ScaleLevels& levels)
      : config_(config), camera_(camera), levels_(levels) {}

  // The previous frame's matched inliers into `current` (its T_cw the prediction), radius
  // `radius` px at the finest level; returns the matches made.
  int match_last_frame(const Frame& last, Frame& current, Map& map, int frame_id, double radius);
  // The local map's `candidates` not yet matched in `current`; counts them visible when in
  // view. Returns the matches made.
  int match_local_map(const std::vector<int>& candidates, Frame& current, Map& map, int frame_id);

 private:
  struct Projection {
    Eigen::Vector3d camera;  // the point in the frame's camera coordinates
    Eigen::Vector2d pixel;
  };
  // False when the point lies behind the frame's camera or projects outside its image.
  bool project(const MapPoint& point, const Frame& frame, Projection& out) const;
  // Best unmatched feature for a point predicted at (u, v, u_right) around `level`; -1 if none.
  int best_feature(const Frame& frame, const MapPoint& point, double u, double v, double u_right, double radius,
                   int min_level, int max_level, bool ratio_test);

  const TrackingConfig& config_;
  const Camera& camera_;
  const ScaleLevels& levels_;
  std::vector<int> nearby_;
};

}  // namespace slamperf::sparse_orb
