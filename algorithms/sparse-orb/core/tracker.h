// Frame-to-local-map tracking and keyframe making, ORB-SLAM2's order reduced to a single
// thread: predict the pose with a constant-velocity model, match the previous frame's points
// by projection, motion-only BA, match the local map's points, motion-only BA again; then
// decide whether the frame becomes a keyframe, which back-projects its unmatched close
// features into new map points (monocular: see mono_point_maker.h) and fuses the newest
// keyframes' points into it (point_fuser.h).
#pragma once

#include "camera.h"
#include "frame.h"
#include "local_mapping.h"
#include "map.h"
#include "mapping_worker.h"
#include "mono_point_maker.h"
#include "point_fuser.h"
#include "pose_optimizer.h"
#include "projection_matcher.h"
#include "relocaliser.h"
#include "sparse_config.h"

#include <slamperf/plugin.h>

#include <memory>
#include <mutex>
#include <vector>

namespace slamperf::sparse_orb {

struct TrackingOutcome {
  slamperf_tracking_status status = SLAMPERF_TRACKING_INITIALISING;
  int last_frame_matches = 0;
  int inliers = 0;            // after the local map
};

class Tracker {
 public:
  Tracker(const TrackingConfig& config, const Camera& camera, const ScaleLevels& levels);

  // A camera without a baseline is monocular: the map starts from two views and keyframes
  // triangulate their points.
  bool monocular() const { return mono_ != nullptr; }

  // Tracks `frame` (features, depth and grid set); sets frame.T_cw.
  TrackingOutcome track(Frame& frame);
  // After track(): whether the frame should become a keyframe, and making it one. Its local BA
  // runs inline (and the frame leaves with the adjusted pose), or in the mapping thread
  // (`threads` 2), timed by `phase`.
  bool wants_keyframe(const Frame& frame) const;
  void insert_keyframe(Frame& frame, ConcurrentPhase phase = {});
  // The frame becomes the previous frame of the next track() (call after insert_keyframe).
  void finish(Frame& frame);

  bool mapping_concurrent() const { return worker_ != nullptr; }
  // Returns once the mapping thread has no job running or waiting.
  void wait_mapping();
  // The map's good points (see Map::cloud).
  std::vector<float> cloud() const;
  // For tests: the map, with no mapping job running.
  const Map& map() const { return map_; }

 private:
  TrackingOutcome track_frame(Frame& frame);
  bool initialise(Frame& frame);
  // The keyframe and its new points, without local BA (the map's lock held).
  void make_keyframe(Frame& frame);
  // The mapping thread's job: local BA around `keyframe`, the map locked only to read and write.
  void adjust_in_background(int keyframe);
  int optimise(Frame& frame);
  void forget_matches(Frame& frame);
  // Relocalises a frame tracked with `tracked_inliers`; keeps the frame as tracked unless the
  // relocalisation finds more inliers.
  bool relocalise(Frame& frame, int tracked_inliers);
  // The outcome of a frame whose pose was found (inliers_ set).
  TrackingOutcome located(TrackingOutcome out, bool relocalised);
  bool is_close(float depth) const { return depth > 0 && depth < close_depth_; }

  TrackingConfig config_;
  Camera camera_;
  ScaleLevels levels_;
  ProjectionMatcher matcher_;
  Relocaliser relocaliser_;
  PoseSolverSettings solver_;
  double close_depth_;
  Map map_;
  LocalMapper local_mapper_;
  PointFuser fuser_;
  Frame last_;
  slamperf_tracking_status last_status_ = SLAMPERF_TRACKING_INITIALISING;
  bool initialised_ = false, have_last_ = false, have_velocity_ = false, lost_ = false;
  Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();  // T_cw(k) * T_cw(k-1)^-1
  int frame_id_ = -1, frames_since_keyframe_ = 0, inliers_ = 0;
  int frames_lost_ = 0;       // in a row, not relocalised
  bool relocalised_ = false;  // this frame: the velocity starts again
  bool after_relocalisation_ = false;  // the next frame is tracked without a prediction
  std::vector<int> saved_points_;
  std::vector<uint8_t> saved_outliers_;
  std::vector<PoseObservation> observations_;
  std::vector<int> observed_feature_, local_;
  std::vector<size_t> fresh_;  // make_keyframe: unmatched features with depth
  std::unique_ptr<MonoPointMaker> mono_;
  // Tracking and the mapping thread share the map: whoever reads or writes it holds this.
  mutable std::mutex map_mutex_;
  std::unique_ptr<MappingWorker> worker_;  // last: joined before the map is destroyed
};

}  // namespace slamperf::sparse_orb
