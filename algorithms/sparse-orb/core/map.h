// The sparse map: 3-D points, each with the descriptor and viewing range it was created with,
// and the keyframes that observe them. The local map tracking matches against is the points of
// the newest keyframes.
#pragma once

#include "feature_set.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace slamperf::sparse_orb {

struct MapPoint {
  Eigen::Vector3d position;
  Descriptor descriptor{};
  Eigen::Vector3d normal;          // mean viewing direction (unit), camera centre to point
  double min_distance = 0, max_distance = 0;  // where its scale can be observed
  int observations = 0;            // keyframes observing it
  int visible = 0, found = 0;      // frames it was predicted in view / matched as inlier
  int created_keyframe = 0;
  int last_local_stamp = -1;       // deduplication while building the local map
  int last_matched_frame = -1;     // already matched in this frame
  int merged_into = -1;            // point fusion: the point this one became (then bad)
  bool bad = false;

  // The pyramid level a feature of this point should appear at from `distance` away.
  int predict_level(double distance, const ScaleLevels& levels) const;
};

// Where a keyframe saw one of its points: the feature's pinhole position, right-image column
// (< 0: none) and pyramid level, what bundle adjustment measures the point against.
struct KeyPointObservation {
  float u = 0, v = 0, u_right = -1;
  int octave = 0;
};

struct KeyFrame {
  int id = 0;
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();
  std::vector<int> points;  // map points it observes
  std::vector<KeyPointObservation> observations;  // parallel to points
  int tracked = 0;          // of those, matched (not made) when it was inserted
};

class Map {
 public:
  std::vector<MapPoint> points;
  std::vector<KeyFrame> keyframes;

  // Points of the newest `window` keyframes, each once and none bad; `stamp` must differ per call.
  void local_points(int window, int stamp, std::vector<int>& out);
  // Good points as xyz triplets.
  std::vector<float> cloud() const;
};

}  // namespace slamperf::sparse_orb
