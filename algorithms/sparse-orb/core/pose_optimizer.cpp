#include "pose_optimizer.h"

#include <Eigen/Cholesky>

#include <cmath>

namespace slamperf::sparse_orb {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

double chi2_of(const PoseObservation& o, const Eigen::Vector3d& r) {
  return whitened_chi2(r, o.stereo(), o.inv_sigma2);
}

double total_cost(const std::vector<PoseObservation>& obs, const Camera& camera, const Eigen::Isometry3d& T,
                  const PoseSolverSettings& s, bool robust) {
  double cost = 0;
  Eigen::Vector3d r;
  for (const PoseObservation& o : obs) {
    if (o.outlier) continue;
    const double delta2 = o.stereo() ? s.chi2_stereo : s.chi2_mono;
    // A point that moved behind the camera costs as much as the gate allows.
    cost += pose_residual(o, camera, T, r, nullptr) ? robust_cost(chi2_of(o, r), delta2, robust)
                                                    : robust_cost(4 * delta2, delta2, true);
  }
  return cost;
}

// Levenberg-Marquardt over the inliers; returns the refined pose.
Eigen::Isometry3d solve(const std::vector<PoseObservation>& obs, const Camera& camera, Eigen::Isometry3d T,
                        const PoseSolverSettings& s, bool robust) {
  double lambda = 1e-4;
  double cost = total_cost(obs, camera, T, s, robust);
  Eigen::Vector3d r;
  Eigen::Matrix<double, 3, 6> J;
  for (int it = 0; it < s.iterations; ++it) {
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Vector6d g = Vector6d::Zero();
    for (const PoseObservation& o : obs) {
      if (o.outlier || !pose_residual(o, camera, T, r, &J)) continue;
      const double delta2 = o.stereo() ? s.chi2_stereo : s.chi2_mono;
      const double w = robust_weight(chi2_of(o, r), delta2, robust) * o.inv_sigma2;
      const int rows = o.stereo() ? 3 : 2;
      H.noalias() += w * J.topRows(rows).transpose() * J.topRows(rows);
      g.noalias() += w * J.topRows(rows).transpose() * r.head(rows);
    }
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      Eigen::Matrix<double, 6, 6> A = H;
      A.diagonal() += lambda * H.diagonal().cwiseMax(1e-9);
      const Vector6d xi = A.ldlt().solve(-g);
      if (!xi.allFinite()) return T;
      const Eigen::Isometry3d candidate = apply_update(T, xi);
      const double c = total_cost(obs, camera, candidate, s, robust);
      if (c < cost) {
        T = candidate;
        improved = true;
        const bool converged = cost - c < 1e-10 * cost || xi.squaredNorm() < 1e-16;
        cost = c;
        lambda = std::max(lambda / 10, 1e-9);
        if (converged) return T;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  return T;
}

}  // namespace

double whitened_chi2(const Eigen::Vector3d& r, bool stereo, double inv_sigma2) {
  return (stereo ? r.squaredNorm() : r.head<2>().squaredNorm()) * inv_sigma2;
}

double robust_cost(double chi2, double delta2, bool robust) {
  if (!robust || chi2 <= delta2) return chi2;
  return 2 * std::sqrt(chi2 * delta2) - delta2;
}

double robust_weight(double chi2, double delta2, bool robust) {
  if (!robust || chi2 <= delta2) return 1;
  return std::sqrt(delta2 / chi2);
}

bool pose_residual(const PoseObservation& o, const Camera& camera, const Eigen::Isometry3d& T_cw,
                   Eigen::Vector3d& r, Eigen::Matrix<double, 3, 6>* J) {
  const Eigen::Vector3d p = T_cw * o.point_world;
  if (p.z() <= 1e-6) return false;
  const double iz = 1 / p.z();
  const double u = camera.fx * p.x() * iz + camera.cx;
  const double v = camera.fy * p.y() * iz + camera.cy;
  r.x() = u - o.u;
  r.y() = v - o.v;
  r.z() = o.stereo() ? u - camera.bf * iz - o.u_right : 0;
  if (J) {
    Eigen::Matrix3d dproj;  // d(u, v, u_right) / dp
    dproj << camera.fx * iz, 0, -camera.fx * p.x() * iz * iz,
             0, camera.fy * iz, -camera.fy * p.y() * iz * iz,
             camera.fx * iz, 0, (-camera.fx * p.x() + camera.bf) * iz * iz;
    Eigen::Matrix<double, 3, 6> dp;  // dp / dxi for p <- Exp(phi) p + rho
    dp.leftCols<3>().setIdentity();
    dp.rightCols<3>() = -skew(p);
    *J = dproj * dp;
    if (!o.stereo()) J->row(2).setZero();
  }
  return true;
}

Eigen::Isometry3d apply_update(const Eigen::Isometry3d& T_cw, const Vector6d& xi) {
  const Eigen::Vector3d phi = xi.tail<3>();
  const double angle = phi.norm();
  const Eigen::Matrix3d R = angle > 0 ? Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix()
                                      : Eigen::Matrix3d::Identity();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  // Re-orthonormalised: Isometry3d inverts by transposing, and the constant-velocity
  // prediction (T_k T_k-1^-1 T_k) would otherwise double the rounding drift every frame.
  out.linear() = Eigen::Quaterniond(R * T_cw.linear()).normalized().toRotationMatrix();
  out.translation() = R * T_cw.translation() + xi.head<3>();
  return out;
}

int optimise_pose(std::vector<PoseObservation>& observations, const Camera& camera, Eigen::Isometry3d& T_cw,
                  const PoseSolverSettings& settings) {
  int inliers = 0;
  Eigen::Vector3d r;
  for (int round = 0; round < settings.rounds; ++round) {
    T_cw = solve(observations, camera, T_cw, settings, round < 2);
    inliers = 0;
    for (PoseObservation& o : observations) {
      const double gate = o.stereo() ? settings.chi2_stereo : settings.chi2_mono;
      o.outlier = !pose_residual(o, camera, T_cw, r, nullptr) || chi2_of(o, r) > gate;
      if (!o.outlier) ++inliers;
    }
    if (inliers < 10) break;
  }
  return inliers;
}

}  // namespace slamperf::sparse_orb
