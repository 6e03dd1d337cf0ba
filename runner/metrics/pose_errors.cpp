#include "runner/metrics/pose_errors.h"

#include <cmath>
#include <numbers>

#include "runner/common/error.h"

namespace slamperf::metrics {

double rotation_angle(const Eigen::Matrix3d& rotation) {
  const Eigen::Quaterniond q(rotation);  // Shepperd's method, as scipy's from_matrix
  return 2.0 * std::atan2(q.vec().norm(), std::fabs(q.w()));
}

std::vector<double> ape_translation_errors(const Poses& ref, const Poses& est) {
  SLAMPERF_CHECK(ref.size() == est.size());
  std::vector<double> errors(ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i)
    errors[i] = (est[i].translation() - ref[i].translation()).norm();
  return errors;
}

IndexPairs rpe_pairs(const Poses& poses, double delta, RpeUnit unit, bool all_pairs,
                     double relative_tolerance) {
  IndexPairs pairs;
  const std::size_t n = poses.size();
  if (n < 2) return pairs;
  if (unit == RpeUnit::Frames) {
    const auto step = static_cast<std::size_t>(delta);
    SLAMPERF_CHECK(step >= 1);
    if (all_pairs) {
      for (std::size_t i = 0; i + step < n; ++i) pairs.emplace_back(i, i + step);
    } else {
      for (std::size_t i = 0; i + step < n; i += step) pairs.emplace_back(i, i + step);
    }
    return pairs;
  }
  if (all_pairs) {
    // d: cumulative path length (numpy cumsum of the step norms).
    std::vector<double> d(n, 0.0);
    for (std::size_t i = 1; i < n; ++i)
      d[i] = d[i - 1] + (poses[i - 1].translation() - poses[i].translation()).norm();
    const double tolerance = delta * relative_tolerance;
    std::size_t j = 1;  // the argmin only moves forward with i (d is non-decreasing)
    for (std::size_t i = 0; i + 1 < n; ++i) {
      auto gap = [&](std::size_t k) { return std::fabs(d[k] - d[i] - delta); };
      if (j < i + 1) j = i + 1;
      // j: the last index still short of Δ (or i + 1); the minimum is at j or j + 1.
      while (j + 1 < n && d[j + 1] - d[i] - delta <= 0) ++j;
      std::size_t best = (j + 1 < n && gap(j + 1) < gap(j)) ? j + 1 : j;
      // numpy argmin: the first index with the minimal value.
      while (best > i + 1 && gap(best - 1) == gap(best)) --best;
      if (gap(best) <= tolerance) pairs.emplace_back(i, best);
    }
    return pairs;
  }
  std::vector<std::size_t> ids;
  double path = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) path += (poses[i].translation() - poses[i - 1].translation()).norm();
    if (path >= delta) {
      ids.push_back(i);
      path = 0.0;
    }
  }
  for (std::size_t k = 0; k + 1 < ids.size(); ++k) pairs.emplace_back(ids[k], ids[k + 1]);
  return pairs;
}

RpeErrors rpe_errors(const Poses& ref, const Poses& est, const IndexPairs& pairs) {
  SLAMPERF_CHECK(ref.size() == est.size());
  RpeErrors errors;
  errors.trans.reserve(pairs.size());
  errors.rot_deg.reserve(pairs.size());
  for (const auto& [i, j] : pairs) {
    const Eigen::Isometry3d ref_rel = ref[i].inverse(Eigen::Isometry) * ref[j];
    const Eigen::Isometry3d est_rel = est[i].inverse(Eigen::Isometry) * est[j];
    const Eigen::Isometry3d e = ref_rel.inverse(Eigen::Isometry) * est_rel;
    errors.trans.push_back(e.translation().norm());
    errors.rot_deg.push_back(rotation_angle(e.linear()) * 180.0 / std::numbers::pi);
  }
  return errors;
}

double slambench_mean_ate(const Poses& ref, const Poses& est) {
  SLAMPERF_CHECK(ref.size() == est.size() && !ref.empty());
  const Eigen::Isometry3d t = ref.front() * est.front().inverse(Eigen::Isometry);
  double sum = 0;
  for (std::size_t i = 0; i < ref.size(); ++i)
    sum += ((t * est[i]).translation() - ref[i].translation()).norm();
  return sum / static_cast<double>(ref.size());
}

}  // namespace slamperf::metrics
