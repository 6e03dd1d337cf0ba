// Umeyama's least-squares similarity transform (Umeyama 1991, eqs. 34–43), as evo's
// geometry.umeyama_alignment: y ≈ c R x + t.
#pragma once
#include <Eigen/Core>

namespace slamperf::metrics {

struct Similarity {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;
};

// x: estimate positions, y: reference positions (one column per matched pose). With
// with_scale = false, c = 1. Throws UserError when fewer than 2 singular values of the
// cross-covariance exceed machine epsilon (evo's rule: e.g. collinear or coincident points).
Similarity umeyama_alignment(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y,
                             bool with_scale);

}  // namespace slamperf::metrics
