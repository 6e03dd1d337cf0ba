#include "projection_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slamperf::sparse_orb {

int ProjectionMatcher::best_feature(const Frame& frame, const MapPoint& point, double u, double v, double u_right,
                                    double radius, int min_level, int max_level, bool ratio_test) {
  frame.features_in_area(u, v, radius, min_level, max_level, nearby_);
  int best = std::numeric_limits<int>::max(), second = best, best_index = -1, best_level = -1, second_level = -1;
  for (int i : nearby_) {
    const size_t k = static_cast<size_t>(i);
    if (frame.map_point[k] >= 0) continue;
    if (u_right >= 0 && frame.u_right[k] >= 0 && std::abs(u_right - frame.u_right[k]) > radius) continue;
    const int d = hamming(point.descriptor, frame.features.descriptors[k]);
    if (d < best) {
      second = best;
      second_level = best_level;
      best = d;
      best_index = i;
      best_level = frame.features.keys[k].octave;
    } else if (d < second) {
      second = d;
      second_level = frame.features.keys[k].octave;
    }
  }
  if (best_index < 0 || best > config_.match_max_distance) return -1;
  // The ratio test only between candidates of one level, as ORB-SLAM2 does: features of
  // neighbouring levels at one place are often the same corner.
  if (ratio_test && best_level == second_level && best > config_.match_ratio * second) return -1;
  return best_index;
}

bool ProjectionMatcher::project(const MapPoint& point, const Frame& frame, Projection& out) const {
  out.camera = frame.T_cw * point.position;
  if (out.camera.z() <= 0) return false;
  out.pixel = camera_.project(out.camera);
  return camera_.in_image(out.pixel.x(), out.pixel.y());
}

int ProjectionMatcher::match_last_frame(const Frame& last, Frame& current, Map& map, int frame_id, double radius) {
  int matches = 0;
  for (size_t i = 0; i < last.size(); ++i) {
    const int id = last.map_point[i];
    if (id < 0 || last.outlier[i]) continue;
    MapPoint& p = map.points[static_cast<size_t>(id)];
    Projection at;
    if (p.bad || p.last_matched_frame == frame_id || !project(p, current, at)) continue;
    const Eigen::Vector3d& pc = at.camera;
    const Eigen::Vector2d& uv = at.pixel;
    const int level = last.features.keys[i].octave;
    const double r = radius * levels_.scale[static_cast<size_t>(level)];
    const double u_right = uv.x() - camera_.bf / pc.z();
    const int f = best_feature(current, p, uv.x(), uv.y(), u_right, r, std::max(level - 1, 0),
                               std::min(level + 1, levels_.count() - 1), false);
    if (f < 0) continue;
    current.map_point[static_cast<size_t>(f)] = id;
    p.last_matched_frame = frame_id;
    ++matches;
  }
  return matches;
}

int ProjectionMatcher::match_local_map(const std::vector<int>& candidates, Frame& current, Map& map, int frame_id) {
  const Eigen::Isometry3d T_wc = current.T_cw.inverse();
  const Eigen::Vector3d centre = T_wc.translation();
  int matches = 0;
  for (int id : candidates) {
    MapPoint& p = map.points[static_cast<size_t>(id)];
    Projection at;
    if (p.bad || p.last_matched_frame == frame_id || !project(p, current, at)) continue;
    const Eigen::Vector3d& pc = at.camera;
    const Eigen::Vector2d& uv = at.pixel;
    const Eigen::Vector3d ray = p.position - centre;
    const double distance = ray.norm();
    if (distance < 0.8 * p.min_distance || distance > 1.2 * p.max_distance) continue;
    const double view_cos = ray.dot(p.normal) / distance;
    if (view_cos < 0.5) continue;
    ++p.visible;
    const int level = p.predict_level(distance, levels_);
    // Wider where the point is seen from further off its usual direction (ORB-SLAM2's rule).
    const double r = config_.local_map_radius * (view_cos > 0.998 ? 1.0 : 1.6) *
                     levels_.scale[static_cast<size_t>(level)];
    const double u_right = uv.x() - camera_.bf / pc.z();
    const int f = best_feature(current, p, uv.x(), uv.y(), u_right, r, std::max(level - 1, 0), level, true);
    if (f < 0) continue;
    current.map_point[static_cast<size_t>(f)] = id;
    p.last_matched_frame = frame_id;
    ++matches;
  }
  return matches;
}

}  // namespace slamperf::sparse_orb
