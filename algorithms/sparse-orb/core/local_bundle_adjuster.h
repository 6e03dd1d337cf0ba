// Local bundle adjustment: keyframe poses and the points they observe refined together,
// ORB-SLAM2's way — Levenberg-Marquardt over SE(3) poses (the left update pose_optimizer uses)
// and 3-D points, the reprojection residuals weighted by the inverse variance of their pyramid
// level. An observation with a right coordinate has a third residual, the disparity u - u_R
// rather than ORB-SLAM2's u_R: u_R is u less a disparity measured far more precisely than the
// keypoint (stereo patch matching, or RGB-D depth), so the two errors are not independent and
// weighting them so would let keypoint noise move points along their depth; the disparity gets
// its own, smaller, sigma. Two rounds: the first with a Huber kernel,
// then observations failing the chi-square gate (5.991 for 2-D, 7.815 for 3-D ones) or behind
// their camera are set aside and the rest optimised again without it; the gate then flags the
// outliers. Each step solves the normal equations by the Schur complement: the 3x3 point blocks
// are eliminated and the reduced camera system is solved dense (a window is a few tens of
// keyframes). A pure solver: no map types, the caller maps its keyframes and points to indices.
#pragma once

#include "camera.h"
#include "pose_optimizer.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace slamperf::sparse_orb {

struct BaKeyFrame {
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();
  bool fixed = false;  // takes part in the residuals but does not move
};

struct BaObservation {
  int keyframe = 0, point = 0;  // indices into the keyframes and points given to optimise()
  double u = 0, v = 0;
  double u_right = -1;    // < 0: a 2-D observation
  double inv_sigma2 = 1;  // 1 / pixel variance at the feature's level
  bool outlier = false;   // set by optimise()

  bool stereo() const { return u_right >= 0; }
};

struct LocalBaSettings {
  int iterations = 10;  // Levenberg-Marquardt iterations of the second round; the first has half
  double disparity_sigma = 0.2;  // of the keypoint's sigma at its level
  double chi2_mono = 5.991, chi2_stereo = 7.815;
};

// Residual (predicted minus measured: u, v and, with a right coordinate, the disparity divided
// by `disparity_sigma`; else 0) and, when given, its Jacobians for pose_residual's left pose
// update and for the point's world coordinates. False when the point lies behind the camera.
bool ba_residual(const BaObservation& o, const Camera& camera, const Eigen::Isometry3d& T_cw,
                 const Eigen::Vector3d& point, double disparity_sigma, Eigen::Vector3d& r,
                 Eigen::Matrix<double, 3, 6>* J_pose, Eigen::Matrix3d* J_point);

class LocalBundleAdjuster {
 public:
  // Refines the poses of the keyframes not fixed and every point observed by an inlier, and
  // sets each observation's outlier flag; returns the number of inliers. Needs at least one
  // fixed keyframe unless every observation is a 3-D one (the gauge is otherwise free).
  int optimise(std::vector<BaKeyFrame>& keyframes, std::vector<Eigen::Vector3d>& points,
               std::vector<BaObservation>& observations, const Camera& camera, const LocalBaSettings& settings = {});

 private:
  using Matrix63 = Eigen::Matrix<double, 6, 3>;

  void solve(std::vector<BaKeyFrame>& keyframes, std::vector<Eigen::Vector3d>& points,
             const std::vector<BaObservation>& observations, const Camera& camera, const LocalBaSettings& s,
             int iterations, bool robust);
  double total_cost(const std::vector<BaKeyFrame>& keyframes, const std::vector<Eigen::Vector3d>& points,
                    const std::vector<BaObservation>& observations, const Camera& camera,
                    const LocalBaSettings& s, bool robust) const;
  void linearise(const std::vector<BaKeyFrame>& keyframes, const std::vector<Eigen::Vector3d>& points,
                 const std::vector<BaObservation>& observations, const Camera& camera, const LocalBaSettings& s,
                 bool robust);
  // The damped step into pose_step_ and point_step_; false when it is not finite.
  bool step(double lambda, size_t point_count);
  bool step_is_tiny(size_t point_count) const;

  // Per solve: each keyframe's and each observation's pose variable (-1: fixed), the inlier
  // observations grouped by point (by_point_[point_start_[p] .. point_start_[p + 1])).
  std::vector<int> pose_index_, obs_pose_, point_start_, by_point_, fill_;
  // The normal equations: reduced-system blocks and per-observation pose-point blocks.
  Eigen::MatrixXd H_pose_, S_;
  Eigen::VectorXd g_pose_, rhs_, pose_step_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;  // a member: its storage is kept between steps
  std::vector<Eigen::Matrix3d> H_point_, V_inv_;
  std::vector<Eigen::Vector3d> g_point_, point_step_;
  std::vector<Matrix63> W_, WVinv_;
  std::vector<uint8_t> point_solvable_;
  std::vector<BaKeyFrame> trial_keyframes_;
  std::vector<Eigen::Vector3d> trial_points_;
};

}  // namespace slamperf::sparse_orb
