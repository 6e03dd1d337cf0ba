// Local bundle adjustment after a keyframe is inserted, ORB-SLAM2's local window: the new
// keyframe and its most covisible keyframes (sharing at least 15 points) move, with the points
// they observe; other keyframes observing those points hold still, and so does the first
// keyframe (the world). Poses and points are written back, outlier observations leave their
// keyframe and point, and a point no keyframe observes any more is bad.
#pragma once

#include "camera.h"
#include "feature_set.h"
#include "local_bundle_adjuster.h"
#include "map.h"

#include <vector>

namespace slamperf::sparse_orb {

struct LocalMappingSettings {
  int window = 10;      // covisible keyframes optimised with the new one
  int iterations = 10;  // Levenberg-Marquardt iterations (second round); 0: no local BA
  double disparity_sigma = 0.2;  // of the keypoint's sigma
  int min_shared = 15;  // points a keyframe shares with the new one to be covisible
};

class LocalMapper {
 public:
  LocalMapper(const LocalMappingSettings& settings, const Camera& camera, const ScaleLevels& levels);

  // Adjusts the window around keyframe `keyframe` of `map`; returns the outlier observations removed.
  int adjust(Map& map, int keyframe);

  // adjust() in three steps, for the mapping thread: only the first and the last read or write
  // the map (under the tracker's lock); between them the map may grow (keyframes and points
  // appended, points culled or merged by point fusion, which rewrites keyframes' point lists):
  // an outlier observation whose place in its keyframe changed since gather() stays. gather()
  // is false when nothing can move.
  bool gather(const Map& map, int keyframe);
  void solve();
  int write_back(Map& map);

 private:

  LocalMappingSettings settings_;
  Camera camera_;
  ScaleLevels levels_;
  LocalBundleAdjuster solver_;
  std::vector<int> shared_, covisible_, ba_index_, local_index_, keyframe_of_, point_of_;
  std::vector<uint8_t> in_window_;
  std::vector<BaKeyFrame> ba_keyframes_;
  std::vector<Eigen::Vector3d> ba_points_;
  std::vector<BaObservation> ba_observations_;
  std::vector<std::pair<int, int>> slot_;  // each observation's keyframe and index in its points
};

}  // namespace slamperf::sparse_orb
