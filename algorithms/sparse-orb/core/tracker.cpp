#include "tracker.h"

#include "frame_pose.h"

#include <algorithm>

namespace slamperf::sparse_orb {
namespace {

constexpr int kMinInitialPoints = 500;  // features with depth to start a map (ORB-SLAM2's stereo rule)
constexpr int kMinLastFrameMatches = 20;
constexpr int kMinInliersAfterLastFrame = 10;
constexpr int kMinInliers = 30;
constexpr int kSuddenDrop = 4;           // inliers fell below 1/kSuddenDrop of the previous frame's
constexpr int kMinNewPoints = 100;       // a keyframe creates at least this many points when it can

}  // namespace

Tracker::Tracker(const TrackingConfig& config, const Camera& camera, const ScaleLevels& levels)
    : config_(config), camera_(camera), levels_(levels), matcher_(config_, camera_, levels_),
      relocaliser_(config_, camera_, levels_),
      close_depth_(config.depth_threshold * camera.baseline),
      local_mapper_({.window = camera.baseline > 0 ? config.ba_window : config.mono_ba_window,
                     .iterations = config.ba_iterations,
                     .disparity_sigma = config.ba_disparity_sigma},
                    camera_, levels_),
      fuser_({.window = camera.baseline > 0 ? config.fuse_window : config.mono_fuse_window}, camera_, levels_) {
  solver_.iterations = config.pose_iterations;
  if (!(camera_.baseline > 0))
    mono_ = std::make_unique<MonoPointMaker>(camera_, levels_, local_mapper_, config.mono_triangulation_keyframes);
  // Monocular keyframes triangulate against the previous ones' poses: each needs its local BA
  // before the next (a lagging BA let the scale collapse), so monocular maps inline.
  if (config.threads > 1 && !mono_)
    worker_ = std::make_unique<MappingWorker>([this](int keyframe) { adjust_in_background(keyframe); });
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
  make_keyframe(frame);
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
  return optimise_frame_pose(frame, map_, camera_, levels_, solver_, kMinInliersAfterLastFrame, observations_,
                             observed_feature_);
}

TrackingOutcome Tracker::track(Frame& frame) {
  std::lock_guard lock(map_mutex_);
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
  if (after_relocalisation_) {
    // No velocity to predict with: the relocalised frame's points matched by descriptor.
    after_relocalisation_ = false;
    if ((inliers_ = relocaliser_.track_reference(last_, frame, map_, frame_id_)) > 0) return located(out, false);
    frame.T_cw = predicted;
  }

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
  const int previous_inliers = inliers_;
  inliers_ = inliers;

  // Lost, or tracked weakly (fewer inliers than a relocalisation needs) after a sudden drop, the
  // sign of a jump that left a wrong pose only chance matches agree with: a relocalisation that
  // finds more inliers wins. A steadily weak track does not pay for one every frame.
  const bool dropped = inliers < kMinInliers || inliers * kSuddenDrop < previous_inliers;
  if (inliers < config_.reloc_min_inliers && dropped && relocalise(frame, inliers)) return located(out, true);
  if (inliers < kMinInliers) {
    // Lost: keep the prediction; after reloc_frames such frames in a row the map re-anchors
    // here (insert_keyframe) so tracking can go on, in a frame off by the prediction's error.
    out.status = SLAMPERF_TRACKING_LOST;
    frame.T_cw = predicted;
    forget_matches(frame);
    lost_ = ++frames_lost_ > config_.reloc_frames;
    if (lost_) frames_lost_ = 0;
    return out;
  }
  return located(out, false);
}

bool Tracker::relocalise(Frame& frame, int tracked_inliers) {
  const Eigen::Isometry3d tracked = frame.T_cw;
  saved_points_ = frame.map_point;
  saved_outliers_ = frame.outlier;
  forget_matches(frame);
  const int found = relocaliser_.relocalise(frame, map_, frame_id_);
  if (found > tracked_inliers) {
    inliers_ = found;
    return true;
  }
  frame.T_cw = tracked;
  frame.map_point = saved_points_;
  frame.outlier = saved_outliers_;
  for (int id : frame.map_point)
    if (id >= 0) map_.points[static_cast<size_t>(id)].last_matched_frame = frame_id_;
  return false;
}

TrackingOutcome Tracker::located(TrackingOutcome out, bool relocalised) {
  out.status = SLAMPERF_TRACKING_OK;
  out.inliers = inliers_;
  lost_ = false;
  frames_lost_ = 0;
  relocalised_ = relocalised;
  return out;
}

bool Tracker::wants_keyframe(const Frame& frame) const {
  std::lock_guard lock(map_mutex_);
  if (map_.keyframes.empty()) return false;
  if (lost_) return !mono_;  // re-anchor the map where tracking failed (with depth only)
  if (frames_lost_ > 0) return false;  // lost, still relocalising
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

void Tracker::make_keyframe(Frame& frame) {
  KeyFrame kf;
  kf.id = static_cast<int>(map_.keyframes.size());
  // Each feature gives at most one observation (fusion may add a few more): one allocation each.
  kf.points.reserve(frame.size() + frame.size() / 4);
  kf.observations.reserve(frame.size() + frame.size() / 4);
  kf.T_cw = frame.T_cw;
  const Eigen::Isometry3d T_wc = frame.T_cw.inverse();
  const Eigen::Vector3d centre = T_wc.translation();
  for (size_t i = 0; i < frame.size(); ++i) {
    const int id = frame.map_point[i];
    if (id < 0 || frame.outlier[i]) continue;
    kf.points.push_back(id);
    kf.observations.push_back(observed_at(frame, i));
    ++map_.points[static_cast<size_t>(id)].observations;
  }
  // New points from the unmatched features with depth, nearest first: all close ones, and
  // farther ones until at least kMinNewPoints were made.
  std::vector<size_t>& fresh = fresh_;
  fresh.clear();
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
    kf.observations.push_back(observed_at(frame, i));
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
  // And points made two keyframes ago that no later keyframe observes (ORB-SLAM2's second rule;
  // a monocular point starts with its two keyframes).
  if (kf.id >= 2) {
    const int made_by = kf.id - 2, keep_above = mono_ ? 2 : 1;
    for (int id : map_.keyframes[static_cast<size_t>(made_by)].points) {
      MapPoint& p = map_.points[static_cast<size_t>(id)];
      if (p.created_keyframe == made_by && p.observations <= keep_above) p.bad = true;
    }
  }
  // What later frames are compared with: the points this frame tracked, or made when it tracked none.
  kf.tracked = matched + made;
  map_.keyframes.push_back(std::move(kf));
  // The earlier points this keyframe's features duplicate or did not match (see point_fuser.h).
  fuser_.fuse(map_, frame);
  if (mono_) mono_->add_keyframe(frame, map_);
  frames_since_keyframe_ = 0;
  lost_ = false;
}

void Tracker::insert_keyframe(Frame& frame, ConcurrentPhase phase) {
  std::unique_lock lock(map_mutex_);
  make_keyframe(frame);
  const int keyframe = static_cast<int>(map_.keyframes.size()) - 1;
  if (worker_) {
    lock.unlock();
    worker_->submit(keyframe, std::move(phase));
    return;
  }
  // The frame is the keyframe: it leaves with the adjusted pose.
  local_mapper_.adjust(map_, keyframe);
  frame.T_cw = map_.keyframes.back().T_cw;
}

void Tracker::adjust_in_background(int keyframe) {
  {
    std::lock_guard lock(map_mutex_);
    if (!local_mapper_.gather(map_, keyframe)) return;
  }
  local_mapper_.solve();
  std::lock_guard lock(map_mutex_);
  local_mapper_.write_back(map_);
}

void Tracker::wait_mapping() {
  if (worker_) worker_->wait_idle();
}

std::vector<float> Tracker::cloud() const {
  std::lock_guard lock(map_mutex_);
  return map_.cloud();
}

void Tracker::finish(Frame& frame) {
  // A lost frame's pose is the prediction: the velocity stays what it was. A relocalised
  // frame's motion since the last tracked one is unknown: the velocity starts again.
  if (relocalised_) {
    have_velocity_ = relocalised_ = false;
    after_relocalisation_ = true;
  } else if (have_last_ && initialised_ && last_status_ == SLAMPERF_TRACKING_OK) {
    velocity_ = frame.T_cw * last_.T_cw.inverse();
    have_velocity_ = true;
  }
  ++frames_since_keyframe_;
  std::swap(last_, frame);
  have_last_ = initialised_;
}

}  // namespace slamperf::sparse_orb
