#include "tracker.h"

#include <algorithm>

namespace slamperf::sparse_orb {
namespace {

constexpr int kMinInitialPoints = 500;  // features with depth to start a map (ORB-SLAM2's stereo rule)
constexpr int kMinLastFrameMatches = 20;
constexpr int kMinInliersAfterLastFrame = 10;
constexpr int kMinInliers = 30;
constexpr int kMinNewPoints = 100;       // a keyframe creates at least this many points when it can

}  // namespace

Tracker::Tracker(const TrackingConfig& config, const Camera& camera, const ScaleLevels& levels)
    : config_(config), camera_(camera), levels_(levels), matcher_(config_, camera_, levels_),
      close_depth_(config.depth_threshold * camera.baseline) {
  solver_.iterations = config.pose_iterations;
  if (!(camera_.baseline > 0)) mono_ = std::make_unique<MonoPointMaker>(camera_, levels_);
}

bool Tracker::initialise(Frame& frame) {
  if (mono_) {
    if (!mono_->initialise(frame, map_, frame_id_, velocity_)) return false;
    have_velocity_ = initialised_ = true;
    frames_since_keyframe_ = 0;
    return true;
  }
  int with_depth = 0;
  for (size_t i = 0; i < frame.size(); ++i) with_depth += frame.has_depth(i) ? 1 : 0;
  if (with_depth < kMinInitialPoints) return false;
  frame.T_cw = Eigen::Isometry3d::Identity();
  insert_keyframe(frame);
  initialised_ = true;
  return true;
}

void Tracker::forget_matches(Frame& frame) {
  for (size_t i = 0; i < frame.size(); ++i) {
    if (frame.map_point[i] >= 0) map_.points[static_cast<size_t>(frame.map_point[i])].last_matched_frame = -1;
    frame.map_point[i] = -1;
    frame.outlier[i] = 0;
  }
}

int Tracker::optimise(Frame& frame) {
  observations_.clear();
  observed_feature_.clear();
  for (size_t i = 0; i < frame.size(); ++i) {
    if (frame.map_point[i] < 0) continue;
    PoseObservation o;
    o.point_world = map_.points[static_cast<size_t>(frame.map_point[i])].position;
    o.u = frame.points[i].x;
    o.v = frame.points[i].y;
    o.u_right = frame.u_right[i];
    o.inv_sigma2 = levels_.inv_sigma2[static_cast<size_t>(frame.features.keys[i].octave)];
    observations_.push_back(o);
    observed_feature_.push_back(static_cast<int>(i));
  }
  if (observations_.size() < static_cast<size_t>(kMinInliersAfterLastFrame)) return 0;
  Eigen::Isometry3d T = frame.T_cw;
  const int inliers = optimise_pose(observations_, camera_, T, solver_);
  frame.T_cw = T;
  for (size_t k = 0; k < observations_.size(); ++k) {
    const size_t i = static_cast<size_t>(observed_feature_[k]);
    frame.outlier[i] = observations_[k].outlier ? 1 : 0;
  }
  return inliers;
}

TrackingOutcome Tracker::track(Frame& frame) {
  ++frame_id_;
  const TrackingOutcome out = track_frame(frame);
  last_status_ = out.status;
  return out;
}

TrackingOutcome Tracker::track_frame(Frame& frame) {
  TrackingOutcome out;
  if (!initialised_) {
    out.status = initialise(frame) ? SLAMPERF_TRACKING_OK : SLAMPERF_TRACKING_INITIALISING;
    lost_ = false;
    return out;
  }
  frame.T_cw = have_velocity_ ? velocity_ * last_.T_cw : last_.T_cw;
  const Eigen::Isometry3d predicted = frame.T_cw;

  // 1. The previous frame's points around their predicted positions (wider when too few).
  int matches = matcher_.match_last_frame(last_, frame, map_, frame_id_, config_.last_frame_radius);
  if (matches < kMinLastFrameMatches) {
    forget_matches(frame);
    matches = matcher_.match_last_frame(last_, frame, map_, frame_id_, 2 * config_.last_frame_radius);
  }
  out.last_frame_matches = matches;
  int inliers = matches >= kMinLastFrameMatches ? optimise(frame) : 0;
  // Outlier matches are dropped; their points may match again against the local map.
  for (size_t i = 0; i < frame.size(); ++i)
    if (frame.outlier[i]) {
      map_.points[static_cast<size_t>(frame.map_point[i])].last_matched_frame = -1;
      frame.map_point[i] = -1;
      frame.outlier[i] = 0;
    }
  if (inliers < kMinInliersAfterLastFrame) {
    // Try the local map from the prediction before giving up.
    forget_matches(frame);
    frame.T_cw = predicted;
  }

  // 2. The local map.
  map_.local_points(config_.local_window, frame_id_, local_);
  for (size_t i = 0; i < frame.size(); ++i)
    if (frame.map_point[i] >= 0) ++map_.points[static_cast<size_t>(frame.map_point[i])].visible;
  matcher_.match_local_map(local_, frame, map_, frame_id_);
  inliers = optimise(frame);
  for (size_t i = 0; i < frame.size(); ++i)
    if (frame.map_point[i] >= 0 && !frame.outlier[i]) ++map_.points[static_cast<size_t>(frame.map_point[i])].found;
  out.inliers = inliers;
  inliers_ = inliers;

  if (inliers < kMinInliers) {
    // Lost: keep the prediction and start again from here (insert_keyframe re-anchors).
    out.status = SLAMPERF_TRACKING_LOST;
    frame.T_cw = predicted;
    forget_matches(frame);
    lost_ = true;
    return out;
  }
  lost_ = false;
  out.status = SLAMPERF_TRACKING_OK;
  return out;
}

bool Tracker::wants_keyframe(const Frame& frame) const {
  if (map_.keyframes.empty()) return false;
  if (lost_) return !mono_;  // re-anchor the map where tracking failed (with depth only)
  if (inliers_ <= 15) return false;
  const int reference = map_.keyframes.back().tracked;
  int tracked_close = 0, untracked_close = 0;
  for (size_t i = 0; i < frame.size(); ++i) {
    if (!is_close(frame.depth[i])) continue;
    if (frame.map_point[i] >= 0 && !frame.outlier[i]) ++tracked_close;
    else ++untracked_close;
  }
  const bool need_close = tracked_close < 100 && untracked_close > 70;
  return frames_since_keyframe_ >= config_.keyframe_max_frames ||
         inliers_ < config_.keyframe_ratio * reference || need_close;
}

void Tracker::insert_keyframe(Frame& frame) {
  KeyFrame kf;
  kf.id = static_cast<int>(map_.keyframes.size());
  kf.T_cw = frame.T_cw;
  const Eigen::Isometry3d T_wc = frame.T_cw.inverse();
  const Eigen::Vector3d centre = T_wc.translation();
  for (size_t i = 0; i < frame.size(); ++i) {
    const int id = frame.map_point[i];
    if (id < 0 || frame.outlier[i]) continue;
    kf.points.push_back(id);
    ++map_.points[static_cast<size_t>(id)].observations;
  }
  // New points from the unmatched features with depth, nearest first: all close ones, and
  // farther ones until at least kMinNewPoints were made.
  std::vector<size_t> fresh;
  for (size_t i = 0; i < frame.size(); ++i)
    if (frame.has_depth(i) && (frame.map_point[i] < 0 || frame.outlier[i])) fresh.push_back(i);
  std::sort(fresh.begin(), fresh.end(), [&](size_t a, size_t b) { return frame.depth[a] < frame.depth[b]; });
  const int matched = static_cast<int>(kf.points.size());
  int made = 0;
  for (size_t i : fresh) {
    if (!is_close(frame.depth[i]) && made >= kMinNewPoints) break;
    MapPoint p;
    p.position = T_wc * camera_.back_project(frame.points[i].x, frame.points[i].y, frame.depth[i]);
    p.descriptor = frame.features.descriptors[i];
    const Eigen::Vector3d ray = p.position - centre;
    const double distance = ray.norm();
    p.normal = ray / distance;
    p.max_distance = distance * levels_.scale[static_cast<size_t>(frame.features.keys[i].octave)];
    p.min_distance = p.max_distance / levels_.scale.back();
    p.observations = 1;
    p.visible = p.found = 1;
    p.created_keyframe = kf.id;
    p.last_matched_frame = frame_id_;
    const int id = static_cast<int>(map_.points.size());
    map_.points.push_back(p);
    kf.points.push_back(id);
    frame.map_point[i] = id;
    frame.outlier[i] = 0;
    ++made;
  }
  if (mono_) made += mono_->triangulate(frame, kf, map_, frame_id_);
  // Points made by the previous keyframes but rarely found where predicted are dropped
  // (ORB-SLAM2's culling rule: found in under a quarter of the frames they should be in).
  if (!map_.keyframes.empty())
    for (int id : map_.keyframes.back().points) {
      MapPoint& p = map_.points[static_cast<size_t>(id)];
      if (p.visible >= 4 && p.found * 4 < p.visible) p.bad = true;
    }
  // What later frames are compared with: the points this frame tracked, or made when it tracked none.
  kf.tracked = matched + made;
  map_.keyframes.push_back(std::move(kf));
  if (mono_) mono_->add_keyframe(frame, map_);
  frames_since_keyframe_ = 0;
  lost_ = false;
}

void Tracker::finish(Frame& frame) {
  // A lost frame's pose is the prediction: the velocity stays what it was.
  if (have_last_ && initialised_ && last_status_ == SLAMPERF_TRACKING_OK) {
    velocity_ = frame.T_cw * last_.T_cw.inverse();
    have_velocity_ = true;
  }
  ++frames_since_keyframe_;
  std::swap(last_, frame);
  have_last_ = initialised_;
}

}  // namespace slamperf::sparse_orb
