// Motion-only bundle adjustment: the camera pose that best reprojects matched map points,
// ORB-SLAM2's way — Levenberg-Marquardt on SE(3) with a Huber kernel, four rounds each followed
// by chi-square gating (5.991 for 2-D observations, 7.815 for stereo/RGB-D ones with a right
// coordinate), the last two rounds without the kernel.
#pragma once

#include "camera.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace slamperf::sparse_orb {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct PoseObservation {
  Eigen::Vector3d point_world;
  double u = 0, v = 0;
  double u_right = -1;      // < 0: a 2-D observation
  double inv_sigma2 = 1;    // 1 / pixel variance at the feature's level
  bool outlier = false;     // set by optimise_pose

  bool stereo() const { return u_right >= 0; }
};

struct PoseSolverSettings {
  int rounds = 4;
  int iterations = 10;  // per round
  double chi2_mono = 5.991, chi2_stereo = 7.815;
};

// The squared error of a residual whitened by its level's variance (the third row only for
// observations with a right coordinate), and Huber's rho of it with its weight for the
// normal equations (`delta2`: the kernel's width squared; not robust: plain least squares).
double whitened_chi2(const Eigen::Vector3d& r, bool stereo, double inv_sigma2);
double robust_cost(double chi2, double delta2, bool robust);
double robust_weight(double chi2, double delta2, bool robust);

// Residual (predicted minus measured; the third row only for stereo observations) and, when
// `J` is given, its Jacobian for the left update T_cw <- [Exp(phi) | rho] * T_cw with
// xi = (rho, phi). False when the point lies behind the camera.
bool pose_residual(const PoseObservation& o, const Camera& camera, const Eigen::Isometry3d& T_cw,
                   Eigen::Vector3d& r, Eigen::Matrix<double, 3, 6>* J);

// The update pose_residual's Jacobian is taken for.
Eigen::Isometry3d apply_update(const Eigen::Isometry3d& T_cw, const Vector6d& xi);

// Refines `T_cw` in place and marks outliers; returns the number of inliers.
int optimise_pose(std::vector<PoseObservation>& observations, const Camera& camera, Eigen::Isometry3d& T_cw,
                  const PoseSolverSettings& settings = {});

}  // namespace slamperf::sparse_orb
