// Map points for monocular input, where no feature has a depth: the initial map from two views
// (a reference frame and the first later frame the two-view initialiser reconstructs from), and
// each later keyframe's points by triangulating its unmatched features against the newest
// earlier keyframes (ORB-SLAM2's CreateNewMapPoints: descriptor matches that lie on the epipolar
// line, then the triangulation checks and a scale consistency check).
#pragma once

#include "camera.h"
#include "frame.h"
#include "map.h"
#include "local_mapping.h"
#include "two_view_initialiser.h"

#include <Eigen/Geometry>

#include <deque>

namespace slamperf::sparse_orb {

class MonoPointMaker {
 public:
  // `mapper` refines the first two-view map (the tracker's local BA); each keyframe
  // triangulates against the newest `triangulation_keyframes` earlier ones.
  MonoPointMaker(const Camera& camera, const ScaleLevels& levels, LocalMapper& mapper, int triangulation_keyframes);

  // Until it returns true: the frame becomes the reference or is reconstructed against it.
  // True when the map was started: two keyframes (the reference at the world origin, then
  // `frame`, its pose set), their points matched in `frame`; `velocity` the motion per frame
  // between them. `frame_id` counts the frames given to the tracker.
  bool initialise(Frame& frame, Map& map, int frame_id, Eigen::Isometry3d& velocity);

  // New points for the keyframe `kf` being made from `frame` (its pose set): its unmatched
  // features triangulated against the newest earlier keyframes. Returns the points made.
  int triangulate(Frame& frame, KeyFrame& kf, Map& map, int frame_id);
  // After the keyframe is in the map: keeps its features for the next keyframes' triangulation.
  void add_keyframe(const Frame& frame, const Map& map);

 private:
  struct KeyFrameFeatures {
    int id = 0;
    Frame frame;  // features, pinhole positions and which of them have a map point
  };

  MapPoint make_point(const Eigen::Vector3d& position, const Frame& frame, size_t feature,
                      const Eigen::Vector3d& other_centre, int keyframe_id, int frame_id) const;
  void set_reference(const Frame& frame, int frame_id);
  void remember(const Frame& frame, int keyframe_id);
  int triangulate_against(Frame& frame, KeyFrame& kf, KeyFrameFeatures& other, Map& map, int frame_id);

  const Camera& camera_;
  const ScaleLevels& levels_;
  LocalMapper& mapper_;
  TwoViewSettings settings_;
  bool have_reference_ = false;
  Frame reference_;
  int reference_frame_id_ = 0;
  TwoViewResult attempt_;
  size_t triangulation_keyframes_;
  std::deque<KeyFrameFeatures> recent_;  // newest last
};

}  // namespace slamperf::sparse_orb
