#include "runner/metrics/kitti_segments.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "runner/common/error.h"

namespace slamperf::metrics {
namespace {

constexpr float kLengths[] = {100, 200, 300, 400, 500, 600, 700, 800};
constexpr int32_t kStepSize = 10;  // "every second" at 10 Hz
using Matrix4 = Eigen::Matrix4d;

// dist_i = dist_{i-1} + ‖Δt‖, in float as the devkit's trajectoryDistances.
std::vector<float> trajectory_distances(const Poses& poses) {
  std::vector<float> dist(poses.size());
  dist[0] = 0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Eigen::Vector3d& p1 = poses[i - 1].translation();
    const Eigen::Vector3d& p2 = poses[i].translation();
    const float dx = static_cast<float>(p1.x() - p2.x());
    const float dy = static_cast<float>(p1.y() - p2.y());
    const float dz = static_cast<float>(p1.z() - p2.z());
    dist[i] = dist[i - 1] + std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return dist;
}

float rotation_error(const Eigen::Matrix4d& e) {
  const float a = static_cast<float>(e(0, 0));
  const float b = static_cast<float>(e(1, 1));
  const float c = static_cast<float>(e(2, 2));
  const float d = static_cast<float>(0.5 * (a + b + c - 1.0));
  return std::acos(std::max(std::min(d, 1.0f), -1.0f));
}

float translation_error(const Eigen::Matrix4d& e) {
  const float dx = static_cast<float>(e(0, 3));
  const float dy = static_cast<float>(e(1, 3));
  const float dz = static_cast<float>(e(2, 3));
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

std::vector<KittiSegmentError> kitti_segment_errors(const Poses& ref, const Poses& est) {
  SLAMPERF_CHECK(ref.size() == est.size());
  std::vector<KittiSegmentError> errors;
  if (ref.empty()) return errors;
  const std::vector<float> dist = trajectory_distances(ref);
  const auto n = static_cast<int32_t>(ref.size());
  for (int32_t first = 0; first < n; first += kStepSize) {
    for (float len : kLengths) {
      // The smallest i >= first with dist_i > dist_first + len; dist is non-decreasing, so
      // the devkit's linear scan equals an upper_bound.
      const float target = dist[first] + len;
      const auto it = std::upper_bound(dist.begin() + first, dist.end(), target);
      if (it == dist.end()) continue;
      const auto last = static_cast<int32_t>(it - dist.begin());
      // General 4x4 inverses as the devkit's Matrix::inv, not rigid ones: r_err is acos of a
      // float32 value near 1, where one float ulp moves the angle by ~3e-4 rad, so the double
      // matrices must be formed the same way to reproduce a reference bit for bit.
      const Matrix4 delta_gt = ref[first].matrix().inverse() * ref[last].matrix();
      const Matrix4 delta_est = est[first].matrix().inverse() * est[last].matrix();
      const Matrix4 error = delta_est.inverse() * delta_gt;
      const float num_frames = static_cast<float>(last - first + 1);
      KittiSegmentError segment;
      segment.first_frame = first;
      segment.r_err = rotation_error(error) / len;
      segment.t_err = translation_error(error) / len;
      segment.length = len;
      segment.speed = static_cast<float>(len / (0.1 * num_frames));
      errors.push_back(segment);
    }
  }
  return errors;
}

KittiSummary kitti_summary(const std::vector<KittiSegmentError>& segments) {
  SLAMPERF_CHECK(!segments.empty());
  float t_err = 0, r_err = 0;
  for (const auto& s : segments) {
    t_err += s.t_err;
    r_err += s.r_err;
  }
  const float num = static_cast<float>(segments.size());
  KittiSummary summary;
  summary.t_rel_percent = 100.0 * static_cast<double>(t_err / num);
  summary.r_rel_deg_per_100m = static_cast<double>(r_err / num) * 180.0 / std::numbers::pi * 100.0;
  return summary;
}

}  // namespace slamperf::metrics
