#include "runner/trajectory/pose_checks.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace slamperf::detail {

Eigen::Isometry3d pose_from_quaternion(const TextLines& lines, double tx, double ty, double tz,
                                       double qw, double qx, double qy, double qz) {
  Eigen::Quaterniond q(qw, qx, qy, qz);
  const double norm = q.norm();
  if (!(norm > 1e-12)) lines.fail("quaternion has zero norm");
  // Finite components can still overflow the norm (1e200): dividing by inf would give the zero
  // quaternion, read as the identity rotation without a word.
  if (!std::isfinite(norm)) lines.fail("quaternion is out of range (its norm is not finite)");
  q.coeffs() /= norm;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Eigen::Vector3d(tx, ty, tz);
  return pose;
}

Eigen::Isometry3d pose_from_matrix(const TextLines& lines, const Eigen::Matrix<double, 3, 4>& m) {
  const Eigen::Matrix3d r = m.leftCols<3>();
  const double deviation = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(deviation <= 1e-3)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "rotation block is not orthonormal (|R^T R - I| = %.3g)",
                  deviation);
    lines.fail(buf);
  }
  if (r.determinant() < 0) lines.fail("rotation block is a reflection (determinant < 0)");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.matrix().topRows<3>() = m;
  return pose;
}

}  // namespace slamperf::detail
