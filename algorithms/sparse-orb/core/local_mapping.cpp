#include "local_mapping.h"

#include <algorithm>

namespace slamperf::sparse_orb {

LocalMapper::LocalMapper(const LocalMappingSettings& settings, const Camera& camera, const ScaleLevels& levels)
    : settings_(settings), camera_(camera), levels_(levels) {}

bool LocalMapper::gather(const Map& map, int keyframe) {
  if (settings_.iterations <= 0) return false;
  const size_t K = map.keyframes.size(), P = map.points.size();
  const auto good = [&](int id) { return !map.points[static_cast<size_t>(id)].bad; };

  // Covisibility with the new keyframe: its good points marked, then counted in every other one.
  local_index_.assign(P, -1);
  for (int id : map.keyframes[static_cast<size_t>(keyframe)].points)
    if (good(id)) local_index_[static_cast<size_t>(id)] = 0;
  shared_.assign(K, 0);
  covisible_.clear();
  for (size_t k = 0; k < K; ++k) {
    if (static_cast<int>(k) == keyframe) continue;
    for (int id : map.keyframes[k].points) shared_[k] += local_index_[static_cast<size_t>(id)] == 0 ? 1 : 0;
    if (shared_[k] >= settings_.min_shared) covisible_.push_back(static_cast<int>(k));
  }
  // The most covisible first; of equals, the newest.
  std::sort(covisible_.begin(), covisible_.end(), [&](int a, int b) {
    const int sa = shared_[static_cast<size_t>(a)], sb = shared_[static_cast<size_t>(b)];
    return sa != sb ? sa > sb : a > b;
  });
  if (covisible_.size() > static_cast<size_t>(settings_.window)) covisible_.resize(static_cast<size_t>(settings_.window));
  in_window_.assign(K, 0);
  in_window_[static_cast<size_t>(keyframe)] = 1;
  for (int k : covisible_) in_window_[static_cast<size_t>(k)] = 1;

  // The window's good points.
  local_index_.assign(P, -1);
  ba_points_.clear();
  point_of_.clear();
  for (size_t k = 0; k < K; ++k) {
    if (!in_window_[k]) continue;
    for (int id : map.keyframes[k].points) {
      if (!good(id) || local_index_[static_cast<size_t>(id)] >= 0) continue;
      local_index_[static_cast<size_t>(id)] = static_cast<int>(ba_points_.size());
      ba_points_.push_back(map.points[static_cast<size_t>(id)].position);
      point_of_.push_back(id);
    }
  }

  // Every keyframe observing one of them takes part: the window's free (but the first
  // keyframe), the others fixed; and every observation of a window point.
  ba_keyframes_.clear();
  keyframe_of_.clear();
  ba_observations_.clear();
  slot_.clear();
  bool any_fixed = false, any_free = false;
  for (size_t k = 0; k < K; ++k) {
    const KeyFrame& kf = map.keyframes[k];
    const auto observed = [&](int id) { return local_index_[static_cast<size_t>(id)] >= 0; };
    if (!in_window_[k] && std::none_of(kf.points.begin(), kf.points.end(), observed)) continue;
    BaKeyFrame b;
    b.T_cw = kf.T_cw;
    b.fixed = !in_window_[k] || k == 0;
    any_fixed = any_fixed || b.fixed;
    any_free = any_free || !b.fixed;
    const int index = static_cast<int>(ba_keyframes_.size());
    ba_keyframes_.push_back(b);
    keyframe_of_.push_back(static_cast<int>(k));
    for (size_t j = 0; j < kf.points.size(); ++j) {
      if (!observed(kf.points[j])) continue;
      const KeyPointObservation& seen = kf.observations[j];
      BaObservation o;
      o.keyframe = index;
      o.point = local_index_[static_cast<size_t>(kf.points[j])];
      o.u = seen.u;
      o.v = seen.v;
      o.u_right = seen.u_right;
      o.inv_sigma2 = levels_.inv_sigma2[static_cast<size_t>(seen.octave)];
      ba_observations_.push_back(o);
      slot_.emplace_back(static_cast<int>(k), static_cast<int>(j));
    }
  }
  // Nothing holds the gauge (the window's keyframes are all there is, e.g. after a re-anchor):
  // the oldest of them does.
  if (!any_fixed && !ba_keyframes_.empty()) {
    ba_keyframes_.front().fixed = true;
    any_free = std::any_of(ba_keyframes_.begin(), ba_keyframes_.end(), [](const BaKeyFrame& b) { return !b.fixed; });
  }
  return any_free;
}

int LocalMapper::write_back(Map& map) {
  for (size_t i = 0; i < ba_keyframes_.size(); ++i)
    if (!ba_keyframes_[i].fixed) map.keyframes[static_cast<size_t>(keyframe_of_[i])].T_cw = ba_keyframes_[i].T_cw;
  for (size_t p = 0; p < ba_points_.size(); ++p) map.points[static_cast<size_t>(point_of_[p])].position = ba_points_[p];
  int removed = 0;
  for (size_t i = 0; i < ba_observations_.size(); ++i) {
    if (!ba_observations_[i].outlier) continue;
    KeyFrame& kf = map.keyframes[static_cast<size_t>(slot_[i].first)];
    // Point fusion may have rewritten the keyframe's points since gather().
    const auto j = static_cast<size_t>(slot_[i].second);
    if (j >= kf.points.size() || kf.points[j] != point_of_[static_cast<size_t>(ba_observations_[i].point)]) continue;
    int& id = kf.points[j];
    MapPoint& p = map.points[static_cast<size_t>(id)];
    if (--p.observations < 1) p.bad = true;
    id = -1;
    ++removed;
  }
  if (removed == 0) return 0;
  for (int k : keyframe_of_) {
    KeyFrame& kf = map.keyframes[static_cast<size_t>(k)];
    size_t kept = 0;
    for (size_t j = 0; j < kf.points.size(); ++j) {
      if (kf.points[j] < 0) continue;
      kf.points[kept] = kf.points[j];
      kf.observations[kept] = kf.observations[j];
      ++kept;
    }
    kf.points.resize(kept);
    kf.observations.resize(kept);
  }
  return removed;
}

void LocalMapper::solve() {
  LocalBaSettings s;
  s.iterations = settings_.iterations;
  s.disparity_sigma = settings_.disparity_sigma;
  solver_.optimise(ba_keyframes_, ba_points_, ba_observations_, camera_, s);
}

int LocalMapper::adjust(Map& map, int keyframe) {
  if (!gather(map, keyframe)) return 0;
  solve();
  return write_back(map);
}

}  // namespace slamperf::sparse_orb
