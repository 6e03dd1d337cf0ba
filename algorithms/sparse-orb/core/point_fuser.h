// Merging a new keyframe's map points with the earlier points they duplicate (ORB-SLAM2's
// SearchInNeighbors and Fuse, from the earlier keyframes into the new one). A corner that
// tracking did not match gets a second point when the keyframe is made; each such pair then
// pulls the map two ways and splits the observations that tie old and new keyframes together.
// Each point of the newest keyframes that projects onto one of the new keyframe's features,
// at its predicted level and with a close descriptor, joins that feature when the feature has
// no point, or is merged with the feature's point: the one more keyframes observe survives and
// every keyframe observing the other observes it instead.
#pragma once

#include "camera.h"
#include "frame.h"
#include "map.h"

#include <vector>

namespace slamperf::sparse_orb {

struct FusionSettings {
  int window = 20;         // newest keyframes whose points are fused into a new one; 0: none
  double radius = 3;       // px at the predicted level's scale
  int max_distance = 50;   // Hamming (ORB-SLAM2's TH_LOW)
};

class PointFuser {
 public:
  PointFuser(const FusionSettings& settings, const Camera& camera, const ScaleLevels& levels)
      : settings_(settings), camera_(camera), levels_(levels) {}

  // Fuses the window's points into the newest keyframe of `map`, made from `frame` (its
  // features and their points); `frame`'s points follow the keyframe's. Returns the points
  // added or merged.
  int fuse(Map& map, Frame& frame);

  // The point a merged one now lives on.
  static int resolve(const Map& map, int id);

 private:
  // Fuses candidates_ (marked in observers_, as the keyframe's own points are) into the
  // newest keyframe, whose features `frame` holds.
  int fuse_candidates(Map& map, Frame& frame);
  // Rewrites every keyframe's points after merges; each keyframe observes a point once.
  void apply_merges(Map& map);

  FusionSettings settings_;
  Camera camera_;
  ScaleLevels levels_;
  std::vector<int> candidates_, nearby_, last_keyframe_, observers_;
  std::vector<int> targets_;
};

}  // namespace slamperf::sparse_orb
