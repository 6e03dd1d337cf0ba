#include "mono_point_maker.h"

#include "triangulation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slamperf::sparse_orb {
namespace {

constexpr size_t kMinReferenceFeatures = 100;  // a frame with fewer cannot be the reference
constexpr int kMaxReferenceAge = 60;            // frames: an older reference failing still is replaced (a slow
                                                // camera needs more than 30 for the parallax)
constexpr int kMaxTriangulationDistance = 50;   // Hamming (ORB-SLAM2's TH_LOW)
constexpr double kTriangulationRatio = 0.8;     // best below this share of the second best on the line
constexpr double kEpipolarChi2 = 3.841;         // 1 dof, 95 %: distance to the epipolar line / sigma
constexpr double kMinBaselineToDepth = 0.01;    // a keyframe pair closer than this share of the depth is skipped

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Fundamental matrix with x2^T F x1 = 0 for pixels of camera 1 and 2.
Eigen::Matrix3d fundamental(const Camera& camera, const Eigen::Isometry3d& T1, const Eigen::Isometry3d& T2) {
  const Eigen::Isometry3d T21 = T2 * T1.inverse();
  Eigen::Matrix3d K;
  K << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1;
  const Eigen::Matrix3d K_inv = K.inverse();
  return K_inv.transpose() * skew(T21.translation()) * T21.linear() * K_inv;
}

double median_depth(const Map& map, const KeyFrame& kf) {
  std::vector<double> depths;
  for (int id : kf.points) {
    const MapPoint& p = map.points[static_cast<size_t>(id)];
    if (!p.bad) depths.push_back((kf.T_cw * p.position).z());
  }
  if (depths.empty()) return 0;
  std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2), depths.end());
  return depths[depths.size() / 2];
}

Eigen::Vector2d pixel(const Frame& f, size_t i) { return {f.points[i].x, f.points[i].y}; }

}  // namespace

MonoPointMaker::MonoPointMaker(const Camera& camera, const ScaleLevels& levels, LocalMapper& mapper,
                               int triangulation_keyframes)
    : camera_(camera), levels_(levels), mapper_(mapper),
      triangulation_keyframes_(static_cast<size_t>(std::max(1, triangulation_keyframes))) {}

void MonoPointMaker::set_reference(const Frame& frame, int frame_id) {
  have_reference_ = frame.size() >= kMinReferenceFeatures;
  if (!have_reference_) return;
  reference_ = frame;
  reference_frame_id_ = frame_id;
}

MapPoint MonoPointMaker::make_point(const Eigen::Vector3d& position, const Frame& frame, size_t feature,
                                    const Eigen::Vector3d& other_centre, int keyframe_id, int frame_id) const {
  MapPoint p;
  p.position = position;
  p.descriptor = frame.features.descriptors[feature];
  const Eigen::Vector3d ray = position - frame.T_cw.inverse().translation();
  const double distance = ray.norm();
  p.normal = (ray / distance + (position - other_centre).normalized()).normalized();
  p.max_distance = distance * levels_.scale[static_cast<size_t>(frame.features.keys[feature].octave)];
  p.min_distance = p.max_distance / levels_.scale.back();
  p.observations = 2;
  p.visible = p.found = 1;
  p.created_keyframe = keyframe_id;
  p.last_matched_frame = frame_id;
  return p;
}

bool MonoPointMaker::initialise(Frame& frame, Map& map, int frame_id, Eigen::Isometry3d& velocity) {
  if (!have_reference_ || frame_id - reference_frame_id_ > kMaxReferenceAge) {
    set_reference(frame, frame_id);
    return false;
  }
  const std::vector<InitialMatch> matches = match_for_initialisation(reference_, frame, settings_);
  if (static_cast<int>(matches.size()) < settings_.min_matches) {
    set_reference(frame, frame_id);  // the view changed too much: start again from here
    return false;
  }
  std::vector<Eigen::Vector2d> ref(matches.size()), cur(matches.size());
  std::vector<double> sigma2(matches.size());
  for (size_t k = 0; k < matches.size(); ++k) {
    const auto r = static_cast<size_t>(matches[k].ref), c = static_cast<size_t>(matches[k].cur);
    ref[k] = pixel(reference_, r);
    cur[k] = pixel(frame, c);
    sigma2[k] = levels_.sigma2[static_cast<size_t>(reference_.features.keys[r].octave)];
  }
  attempt_ = reconstruct_two_view(camera_, ref, cur, sigma2, settings_);
  if (!attempt_.ok) return false;

  // The reference is the world origin; the two keyframes share every good point.
  reference_.T_cw = Eigen::Isometry3d::Identity();
  frame.T_cw = attempt_.T_cur_ref;
  KeyFrame first, second;
  first.id = static_cast<int>(map.keyframes.size());
  second.id = first.id + 1;
  first.T_cw = reference_.T_cw;
  second.T_cw = frame.T_cw;
  const Eigen::Vector3d ref_centre = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < matches.size(); ++k) {
    if (!attempt_.good[k]) continue;
    const auto r = static_cast<size_t>(matches[k].ref), c = static_cast<size_t>(matches[k].cur);
    const int id = static_cast<int>(map.points.size());
    map.points.push_back(make_point(attempt_.points[k], frame, c, ref_centre, second.id, frame_id));
    first.points.push_back(id);
    first.observations.push_back(observed_at(reference_, r));
    second.points.push_back(id);
    second.observations.push_back(observed_at(frame, c));
    reference_.map_point[r] = id;
    frame.map_point[c] = id;
    frame.outlier[c] = 0;
  }
  first.tracked = second.tracked = static_cast<int>(first.points.size());
  map.keyframes.push_back(std::move(first));
  map.keyframes.push_back(std::move(second));
  // Both views refined together, then the map scaled back to a median depth of 1.
  mapper_.adjust(map, map.keyframes.back().id);
  std::vector<double> depths;
  for (int id : map.keyframes.back().points)
    if (!map.points[static_cast<size_t>(id)].bad) depths.push_back(map.points[static_cast<size_t>(id)].position.z());
  if (static_cast<int>(depths.size()) < settings_.min_triangulated) {  // the adjustment dropped too many: no map yet
    map = Map();
    frame.index(camera_);
    frame.T_cw = Eigen::Isometry3d::Identity();
    reference_.map_point.assign(reference_.size(), -1);
    return false;
  }
  std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2), depths.end());
  const double scale = 1 / depths[depths.size() / 2];
  for (int id : map.keyframes.back().points) map.points[static_cast<size_t>(id)].position *= scale;
  map.keyframes.back().T_cw.translation() *= scale;
  frame.T_cw = map.keyframes.back().T_cw;
  recent_.clear();
  remember(reference_, map.keyframes[map.keyframes.size() - 2].id);
  remember(frame, map.keyframes.back().id);

  // The motion per frame, assuming it was steady since the reference.
  const int frames = std::max(1, frame_id - reference_frame_id_);
  const Eigen::AngleAxisd turn(frame.T_cw.linear());
  velocity = Eigen::Isometry3d::Identity();
  velocity.linear() = Eigen::AngleAxisd(turn.angle() / frames, turn.axis()).toRotationMatrix();
  velocity.translation() = frame.T_cw.translation() / frames;
  have_reference_ = false;
  return true;
}

int MonoPointMaker::triangulate(Frame& frame, KeyFrame& kf, Map& map, int frame_id) {
  int made = 0;
  for (KeyFrameFeatures& other : recent_) made += triangulate_against(frame, kf, other, map, frame_id);
  return made;
}

int MonoPointMaker::triangulate_against(Frame& frame, KeyFrame& kf, KeyFrameFeatures& other, Map& map, int frame_id) {
  KeyFrame& other_kf = map.keyframes[static_cast<size_t>(other.id)];
  const Eigen::Isometry3d& T1 = frame.T_cw;
  const Eigen::Isometry3d& T2 = other_kf.T_cw;
  const Eigen::Vector3d c1 = T1.inverse().translation(), c2 = T2.inverse().translation();
  const double depth = median_depth(map, other_kf);
  if (!(depth > 0) || (c1 - c2).norm() < kMinBaselineToDepth * depth) return 0;
  const Eigen::Matrix3d F21 = fundamental(camera_, T1, T2);
  // The epipole in the other image: features close to it have no usable epipolar line.
  const Eigen::Vector3d e = T2 * c1;
  const bool epipole_in_front = e.z() > 0;
  const Eigen::Vector2d epipole = epipole_in_front ? camera_.project(e) : Eigen::Vector2d::Zero();
  const Frame& f2 = other.frame;
  const double ratio_factor = 1.5 * levels_.scale[std::min<size_t>(1, levels_.scale.size() - 1)];
  TriangulationChecks checks;
  int made = 0;
  for (size_t i = 0; i < frame.size(); ++i) {
    if (frame.map_point[i] >= 0 && !frame.outlier[i]) continue;
    if (frame.points[i].x < 0) continue;  // not undistortable
    const Eigen::Vector3d line = F21 * pixel(frame, i).homogeneous();
    const double line_norm2 = line.x() * line.x() + line.y() * line.y();
    int best = std::numeric_limits<int>::max(), second = best, best_j = -1;
    for (size_t j = 0; j < f2.size(); ++j) {
      if (f2.map_point[j] >= 0 || f2.points[j].x < 0) continue;
      const size_t level = static_cast<size_t>(f2.features.keys[j].octave);
      const Eigen::Vector2d p2 = pixel(f2, j);
      const double num = line.dot(p2.homogeneous());
      if (num * num > kEpipolarChi2 * levels_.sigma2[level] * line_norm2) continue;
      if (epipole_in_front && (p2 - epipole).squaredNorm() < 100 * levels_.sigma2[level]) continue;
      const int d = hamming(frame.features.descriptors[i], f2.features.descriptors[j]);
      if (d < best) {
        second = best;
        best = d;
        best_j = static_cast<int>(j);
      } else if (d < second) {
        second = d;
      }
    }
    if (best_j < 0 || best > kMaxTriangulationDistance || best >= kTriangulationRatio * second) continue;
    const auto j = static_cast<size_t>(best_j);
    const int level1 = frame.features.keys[i].octave, level2 = f2.features.keys[j].octave;
    const TriangulationView a{T1, pixel(frame, i), levels_.sigma2[static_cast<size_t>(level1)]};
    const TriangulationView b{T2, pixel(f2, j), levels_.sigma2[static_cast<size_t>(level2)]};
    Eigen::Vector3d X;
    if (!triangulate_checked(camera_, a, b, checks, X)) continue;
    // The distances to both cameras must agree with the two features' scales.
    const double d1 = (X - c1).norm(), d2 = (X - c2).norm();
    if (!(d1 > 0 && d2 > 0)) continue;
    const double distance_ratio = d2 / d1;
    const double octave_ratio = levels_.scale[static_cast<size_t>(level1)] / levels_.scale[static_cast<size_t>(level2)];
    if (distance_ratio * ratio_factor < octave_ratio || distance_ratio > octave_ratio * ratio_factor) continue;
    const int id = static_cast<int>(map.points.size());
    map.points.push_back(make_point(X, frame, i, c2, kf.id, frame_id));
    kf.points.push_back(id);
    kf.observations.push_back(observed_at(frame, i));
    other_kf.points.push_back(id);
    other_kf.observations.push_back(observed_at(f2, j));
    frame.map_point[i] = id;
    frame.outlier[i] = 0;
    other.frame.map_point[j] = id;
    ++made;
  }
  return made;
}

void MonoPointMaker::add_keyframe(const Frame& frame, const Map& map) { remember(frame, map.keyframes.back().id); }

void MonoPointMaker::remember(const Frame& frame, int keyframe_id) {
  recent_.push_back({keyframe_id, frame});
  while (recent_.size() > triangulation_keyframes_) recent_.pop_front();
}

}  // namespace slamperf::sparse_orb
