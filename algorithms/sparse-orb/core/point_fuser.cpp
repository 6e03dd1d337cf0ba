#include "point_fuser.h"

#include <algorithm>
#include <limits>

namespace slamperf::sparse_orb {
namespace {

constexpr double kMonoChi2 = 5.991;    // 2 dof, 95 %
constexpr double kStereoChi2 = 7.815;  // 3 dof, 95 %

// observers_ marks, per point.
constexpr int kInKeyframe = 1, kCandidate = 2;

}  // namespace

int PointFuser::resolve(const Map& map, int id) {
  while (map.points[static_cast<size_t>(id)].merged_into >= 0) id = map.points[static_cast<size_t>(id)].merged_into;
  return id;
}

int PointFuser::fuse(Map& map, Frame& frame) {
  if (settings_.window <= 0 || map.keyframes.size() < 2) return 0;
  const int newest = static_cast<int>(map.keyframes.size()) - 1;
  observers_.assign(map.points.size(), 0);  // marks the keyframe's own points and the candidates
  for (int id : map.keyframes.back().points) observers_[static_cast<size_t>(id)] = kInKeyframe;
  candidates_.clear();
  const int first = std::max(0, newest - settings_.window);
  for (int k = newest - 1; k >= first; --k)
    for (int id : map.keyframes[static_cast<size_t>(k)].points) {
      int& mark = observers_[static_cast<size_t>(id)];
      if (mark != 0 || map.points[static_cast<size_t>(id)].bad) continue;
      mark = kCandidate;
      candidates_.push_back(id);
    }
  return fuse_candidates(map, frame);
}

int PointFuser::fuse_candidates(Map& map, Frame& frame) {
  KeyFrame& kf = map.keyframes.back();
  const Eigen::Vector3d centre = kf.T_cw.inverse().translation();
  targets_.clear();
  int fused = 0;
  for (int id : candidates_) {
    MapPoint& p = map.points[static_cast<size_t>(id)];
    if (p.bad || observers_[static_cast<size_t>(id)] == kInKeyframe) continue;
    const Eigen::Vector3d pc = kf.T_cw * p.position;
    if (pc.z() <= 0) continue;
    const Eigen::Vector2d uv = camera_.project(pc);
    if (!camera_.in_image(uv.x(), uv.y())) continue;
    const Eigen::Vector3d ray = p.position - centre;
    const double distance = ray.norm();
    if (distance < 0.8 * p.min_distance || distance > 1.2 * p.max_distance) continue;
    if (ray.dot(p.normal) < 0.5 * distance) continue;
    const int level = p.predict_level(distance, levels_);
    const double u_right = uv.x() - camera_.bf / pc.z();
    frame.features_in_area(uv.x(), uv.y(), settings_.radius * levels_.scale[static_cast<size_t>(level)],
                           std::max(level - 1, 0), level, nearby_);
    int best = std::numeric_limits<int>::max(), best_feature = -1;
    for (int f : nearby_) {
      const auto i = static_cast<size_t>(f);
      const double du = uv.x() - frame.points[i].x, dv = uv.y() - frame.points[i].y;
      double e2 = du * du + dv * dv, chi2 = kMonoChi2;
      if (camera_.bf > 0 && frame.u_right[i] >= 0) {
        const double dr = u_right - frame.u_right[i];
        e2 += dr * dr;
        chi2 = kStereoChi2;
      }
      if (e2 * levels_.inv_sigma2[static_cast<size_t>(frame.features.keys[i].octave)] > chi2) continue;
      const int d = hamming(p.descriptor, frame.features.descriptors[i]);
      if (d < best) {
        best = d;
        best_feature = f;
      }
    }
    if (best_feature < 0 || best > settings_.max_distance) continue;
    const auto i = static_cast<size_t>(best_feature);
    int held = frame.map_point[i] >= 0 && !frame.outlier[i] ? resolve(map, frame.map_point[i]) : -1;
    if (held >= 0 && map.points[static_cast<size_t>(held)].bad) held = -1;  // culled since
    if (held < 0) {
      // The feature had no point: the keyframe observes this one there.
      kf.points.push_back(id);
      kf.observations.push_back(observed_at(frame, i));
      frame.map_point[i] = id;
      frame.outlier[i] = 0;
      ++p.observations;
      observers_[static_cast<size_t>(id)] = kInKeyframe;
      ++fused;
      continue;
    }
    if (held == id) continue;
    MapPoint& q = map.points[static_cast<size_t>(held)];
    const int survivor = q.observations > p.observations ? held : id;
    const int merged = survivor == id ? held : id;
    MapPoint& s = map.points[static_cast<size_t>(survivor)];
    MapPoint& m = map.points[static_cast<size_t>(merged)];
    s.visible += m.visible;
    s.found += m.found;
    m.bad = true;
    m.observations = 0;
    m.merged_into = survivor;
    targets_.push_back(survivor);
    frame.map_point[i] = survivor;
    ++fused;
  }
  if (!targets_.empty()) {
    apply_merges(map);
    for (int& id : frame.map_point)
      if (id >= 0) id = resolve(map, id);
  }
  return fused;
}

void PointFuser::apply_merges(Map& map) {
  last_keyframe_.assign(map.points.size(), -1);
  observers_.assign(map.points.size(), 0);  // now: keyframes observing each point
  for (KeyFrame& kf : map.keyframes) {
    size_t kept = 0;
    for (size_t j = 0; j < kf.points.size(); ++j) {
      const int id = resolve(map, kf.points[j]);
      int& seen_in = last_keyframe_[static_cast<size_t>(id)];
      if (seen_in == kf.id) continue;  // saw both points of a merged pair: one observation stays
      seen_in = kf.id;
      ++observers_[static_cast<size_t>(id)];
      kf.points[kept] = id;
      kf.observations[kept] = kf.observations[j];
      ++kept;
    }
    kf.points.resize(kept);
    kf.observations.resize(kept);
  }
  for (int id : targets_) {
    const int survivor = resolve(map, id);
    map.points[static_cast<size_t>(survivor)].observations = observers_[static_cast<size_t>(survivor)];
  }
}

}  // namespace slamperf::sparse_orb
