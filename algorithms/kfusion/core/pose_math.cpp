#include "pose_math.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>

namespace slamperf::kfusion {

bool solve_icp_step(const double (&sums)[Reduction::kSize], Vector6d& xi) {
  Eigen::Matrix<double, 6, 6> A;
  Vector6d b;
  int k = Reduction::kJtJ;
  for (int r = 0; r < 6; ++r) {
    b(r) = sums[Reduction::kJte + r];
    for (int c = r; c < 6; ++c) {
      A(r, c) = sums[k];
      A(c, r) = sums[k];
      ++k;
    }
  }
  if (sums[Reduction::kInliers] < 6) return false;
  // LDLT on the normal equations; reject ill-conditioned systems like SLAMBench's SVD
  // (condition 1e6), judged on the pivots.
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(A);
  if (ldlt.info() != Eigen::Success) return false;
  const auto d = ldlt.vectorD();
  const double dmax = d.cwiseAbs().maxCoeff();
  const double dmin = d.minCoeff();
  if (!(dmin > dmax * 1e-12)) return false;
  xi = ldlt.solve(b);
  return xi.allFinite();
}

Eigen::Matrix4d se3_exp(const Vector6d& xi) {
  const Eigen::Vector3d v = xi.head<3>();
  const Eigen::Vector3d w = xi.tail<3>();
  const double theta = w.norm();
  Eigen::Matrix3d W;
  W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d V = Eigen::Matrix3d::Identity();
  if (theta > 1e-12) {
    const double a = std::sin(theta) / theta;
    const double b = (1 - std::cos(theta)) / (theta * theta);
    const double c = (1 - a) / (theta * theta);
    R += a * W + b * W * W;
    V += b * W + c * W * W;
  } else {
    R += W;
    V += 0.5 * W;
  }
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = V * v;
  return T;
}

Mat4f to_mat4f(const Eigen::Matrix4d& m) {
  Mat4f out{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out.m[r * 4 + c] = static_cast<float>(m(r, c));
  return out;
}

Eigen::Matrix4d to_matrix4d(const Mat4f& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = m.m[r * 4 + c];
  return out;
}

Eigen::Matrix4d camera_matrix(const Intrinsics& k) {
  Eigen::Matrix4d K = Eigen::Matrix4d::Identity();
  K(0, 0) = k.fx;
  K(0, 2) = k.cx;
  K(1, 1) = k.fy;
  K(1, 2) = k.cy;
  return K;
}

Eigen::Matrix4d rigid_inverse(const Eigen::Matrix4d& T) {
  Eigen::Matrix4d inv = Eigen::Matrix4d::Identity();
  const Eigen::Matrix3d Rt = T.topLeftCorner<3, 3>().transpose();
  inv.topLeftCorner<3, 3>() = Rt;
  inv.topRightCorner<3, 1>() = -Rt * T.topRightCorner<3, 1>();
  return inv;
}

}  // namespace slamperf::kfusion
