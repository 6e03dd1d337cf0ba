#include "local_bundle_adjuster.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace slamperf::sparse_orb {
namespace {

double gate_of(const BaObservation& o, const LocalBaSettings& s) { return o.stereo() ? s.chi2_stereo : s.chi2_mono; }

PoseObservation as_pose_observation(const BaObservation& o, const Eigen::Vector3d& point) {
  PoseObservation p;
  p.point_world = point;
  p.u = o.u;
  p.v = o.v;
  p.u_right = o.u_right;
  p.inv_sigma2 = o.inv_sigma2;
  return p;
}

}  // namespace

bool ba_residual(const BaObservation& o, const Camera& camera, const Eigen::Isometry3d& T_cw,
                 const Eigen::Vector3d& point, double disparity_sigma, Eigen::Vector3d& r,
                 Eigen::Matrix<double, 3, 6>* J_pose, Eigen::Matrix3d* J_point) {
  Eigen::Matrix<double, 3, 6> J;
  if (!pose_residual(as_pose_observation(o, point), camera, T_cw, r, J_pose || J_point ? &J : nullptr)) return false;
  if (o.stereo()) {
    // pose_residual's third row is u_R's; the disparity residual is (u - u_R)'s.
    const double k = 1 / disparity_sigma;
    r.z() = k * (r.x() - r.z());
    J.row(2) = k * (J.row(0) - J.row(2));
  }
  if (J_pose) *J_pose = J;
  // The update's translation part moves the camera-frame point one for one, so its columns
  // are d(residual)/d(camera-frame point); the world point reaches it through R_cw.
  if (J_point) *J_point = J.leftCols<3>() * T_cw.linear();
  return true;
}

double LocalBundleAdjuster::total_cost(const std::vector<BaKeyFrame>& keyframes,
                                       const std::vector<Eigen::Vector3d>& points,
                                       const std::vector<BaObservation>& observations, const Camera& camera,
                                       const LocalBaSettings& s, bool robust) const {
  double cost = 0;
  Eigen::Vector3d r;
  for (const BaObservation& o : observations) {
    if (o.outlier) continue;
    const double delta2 = gate_of(o, s);
    const size_t k = static_cast<size_t>(o.keyframe), p = static_cast<size_t>(o.point);
    // A point that moved behind the camera costs as much as the gate allows.
    cost += ba_residual(o, camera, keyframes[k].T_cw, points[p], s.disparity_sigma, r, nullptr, nullptr)
                ? robust_cost(whitened_chi2(r, o.stereo(), o.inv_sigma2), delta2, robust)
                : robust_cost(4 * delta2, delta2, true);
  }
  return cost;
}

void LocalBundleAdjuster::linearise(const std::vector<BaKeyFrame>& keyframes,
                                    const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<BaObservation>& observations, const Camera& camera,
                                    const LocalBaSettings& s, bool robust) {
  H_pose_.setZero();
  g_pose_.setZero();
  std::fill(H_point_.begin(), H_point_.end(), Eigen::Matrix3d::Zero());
  std::fill(g_point_.begin(), g_point_.end(), Eigen::Vector3d::Zero());
  Eigen::Vector3d r;
  Eigen::Matrix<double, 3, 6> Jc;
  Eigen::Matrix3d Jx;
  for (size_t i = 0; i < observations.size(); ++i) {
    const BaObservation& o = observations[i];
    W_[i].setZero();
    const size_t k = static_cast<size_t>(o.keyframe), p = static_cast<size_t>(o.point);
    if (o.outlier || !ba_residual(o, camera, keyframes[k].T_cw, points[p], s.disparity_sigma, r, &Jc, &Jx)) continue;
    const double w = robust_weight(whitened_chi2(r, o.stereo(), o.inv_sigma2), gate_of(o, s), robust) * o.inv_sigma2;
    // A 2-D observation's third row (residual and Jacobians) is zero: fixed-size products serve both.
    const Eigen::Matrix<double, 6, 3> wJcT = w * Jc.transpose();
    H_point_[p].noalias() += w * Jx.transpose() * Jx;
    g_point_[p].noalias() += w * Jx.transpose() * r;
    const int c = pose_index_[k];
    if (c < 0) continue;
    H_pose_.block<6, 6>(6 * c, 6 * c).noalias() += wJcT * Jc;
    g_pose_.segment<6>(6 * c).noalias() += wJcT * r;
    W_[i].noalias() = wJcT * Jx;
  }
}

bool LocalBundleAdjuster::step(double lambda, size_t point_count) {
  const std::vector<int>& obs_keyframe = obs_pose_;
  S_ = H_pose_;
  S_.diagonal() += lambda * H_pose_.diagonal().cwiseMax(1e-9);
  rhs_ = -g_pose_;
  for (size_t p = 0; p < point_count; ++p) {
    Eigen::Matrix3d V = H_point_[p];
    V.diagonal() += lambda * H_point_[p].diagonal().cwiseMax(1e-9);
    const Eigen::LLT<Eigen::Matrix3d> llt(V);
    // A point without a usable observation stays where it is.
    point_solvable_[p] = llt.info() == Eigen::Success && H_point_[p].trace() > 0;
    if (!point_solvable_[p]) continue;
    V_inv_[p] = llt.solve(Eigen::Matrix3d::Identity());
    for (int a = point_start_[p]; a < point_start_[p + 1]; ++a) {
      const size_t i = static_cast<size_t>(by_point_[static_cast<size_t>(a)]);
      const int ci = obs_keyframe[i];
      if (ci < 0) continue;
      WVinv_[i].noalias() = W_[i] * V_inv_[p];
      rhs_.segment<6>(6 * ci).noalias() += WVinv_[i] * g_point_[p];
      // The lower block triangle only: the LDLT below reads no more.
      for (int b = point_start_[p]; b < point_start_[p + 1]; ++b) {
        const size_t j = static_cast<size_t>(by_point_[static_cast<size_t>(b)]);
        const int cj = obs_keyframe[j];
        if (cj >= 0 && cj <= ci) S_.block<6, 6>(6 * ci, 6 * cj).noalias() -= WVinv_[i] * W_[j].transpose();
      }
    }
  }
  pose_step_.setZero();
  if (S_.rows() > 0) pose_step_ = ldlt_.compute(S_).solve(rhs_);  // reads the lower triangle
  if (!pose_step_.allFinite()) return false;
  for (size_t p = 0; p < point_count; ++p) {
    point_step_[p].setZero();
    if (!point_solvable_[p]) continue;
    Eigen::Vector3d b = -g_point_[p];
    for (int a = point_start_[p]; a < point_start_[p + 1]; ++a) {
      const size_t i = static_cast<size_t>(by_point_[static_cast<size_t>(a)]);
      if (obs_keyframe[i] >= 0) b.noalias() -= W_[i].transpose() * pose_step_.segment<6>(6 * obs_keyframe[i]);
    }
    point_step_[p] = V_inv_[p] * b;
    if (!point_step_[p].allFinite()) return false;
  }
  return true;
}

bool LocalBundleAdjuster::step_is_tiny(size_t point_count) const {
  if (pose_step_.size() > 0 && pose_step_.lpNorm<Eigen::Infinity>() > 1e-12) return false;
  for (size_t p = 0; p < point_count; ++p)
    if (point_step_[p].lpNorm<Eigen::Infinity>() > 1e-12) return false;
  return true;
}

void LocalBundleAdjuster::solve(std::vector<BaKeyFrame>& keyframes, std::vector<Eigen::Vector3d>& points,
                                const std::vector<BaObservation>& observations, const Camera& camera,
                                const LocalBaSettings& s, int iterations, bool robust) {
  // Variables: the free keyframes, in order, and every point.
  pose_index_.assign(keyframes.size(), -1);
  int poses = 0;
  for (size_t k = 0; k < keyframes.size(); ++k)
    if (!keyframes[k].fixed) pose_index_[k] = poses++;
  const size_t P = points.size();
  // The inlier observations grouped by point.
  point_start_.assign(P + 1, 0);
  obs_pose_.resize(observations.size());
  for (size_t i = 0; i < observations.size(); ++i) {
    obs_pose_[i] = pose_index_[static_cast<size_t>(observations[i].keyframe)];
    if (!observations[i].outlier) ++point_start_[static_cast<size_t>(observations[i].point) + 1];
  }
  for (size_t p = 0; p < P; ++p) point_start_[p + 1] += point_start_[p];
  by_point_.resize(static_cast<size_t>(point_start_[P]));
  fill_.assign(point_start_.begin(), point_start_.end() - 1);
  for (size_t i = 0; i < observations.size(); ++i)
    if (!observations[i].outlier) by_point_[static_cast<size_t>(fill_[static_cast<size_t>(observations[i].point)]++)] = static_cast<int>(i);

  H_pose_.resize(6 * poses, 6 * poses);
  g_pose_.resize(6 * poses);
  pose_step_.resize(6 * poses);
  H_point_.resize(P);
  g_point_.resize(P);
  V_inv_.resize(P);
  point_step_.resize(P);
  point_solvable_.resize(P);
  W_.resize(observations.size());
  WVinv_.resize(observations.size());

  double lambda = 1e-4;
  double cost = total_cost(keyframes, points, observations, camera, s, robust);
  for (int it = 0; it < iterations; ++it) {
    linearise(keyframes, points, observations, camera, s, robust);
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      if (!step(lambda, P)) return;
      trial_keyframes_ = keyframes;
      for (size_t k = 0; k < keyframes.size(); ++k)
        if (pose_index_[k] >= 0)
          trial_keyframes_[k].T_cw = apply_update(keyframes[k].T_cw, pose_step_.segment<6>(6 * pose_index_[k]));
      trial_points_.resize(P);
      for (size_t p = 0; p < P; ++p) trial_points_[p] = points[p] + point_step_[p];
      const double c = total_cost(trial_keyframes_, trial_points_, observations, camera, s, robust);
      if (c < cost) {
        // Converged when a step gains under 0.01 % (further steps do not change the
        // trajectory measurably) or stops moving anything.
        const bool converged = cost - c < 1e-4 * cost || step_is_tiny(P);
        std::swap(keyframes, trial_keyframes_);
        std::swap(points, trial_points_);
        cost = c;
        improved = true;
        lambda = std::max(lambda / 10, 1e-9);
        if (converged) return;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) return;
  }
}

int LocalBundleAdjuster::optimise(std::vector<BaKeyFrame>& keyframes, std::vector<Eigen::Vector3d>& points,
                                  std::vector<BaObservation>& observations, const Camera& camera,
                                  const LocalBaSettings& settings) {
  const auto gate = [&] {
    int inliers = 0;
    Eigen::Vector3d r;
    for (BaObservation& o : observations) {
      const size_t k = static_cast<size_t>(o.keyframe), p = static_cast<size_t>(o.point);
      o.outlier = !ba_residual(o, camera, keyframes[k].T_cw, points[p], settings.disparity_sigma, r, nullptr, nullptr) ||
                  whitened_chi2(r, o.stereo(), o.inv_sigma2) > gate_of(o, settings);
      inliers += o.outlier ? 0 : 1;
    }
    return inliers;
  };
  for (BaObservation& o : observations) o.outlier = false;
  if (settings.iterations > 0) {
    // ORB-SLAM2's rounds: half the iterations with the kernel, the rest without the outliers.
    solve(keyframes, points, observations, camera, settings, (settings.iterations + 1) / 2, true);
    gate();
    solve(keyframes, points, observations, camera, settings, settings.iterations, false);
  }
  return gate();
}

}  // namespace slamperf::sparse_orb
