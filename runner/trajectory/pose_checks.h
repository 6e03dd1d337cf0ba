// Building poses from file values, with the checks every reader shares.
#pragma once
#include <Eigen/Geometry>

#include "runner/trajectory/text_lines.h"

namespace slamperf::detail {

// Pose from a position and a quaternion (normalised; a zero-norm quaternion is an error).
Eigen::Isometry3d pose_from_quaternion(const TextLines& lines, double tx, double ty, double tz,
                                       double qw, double qx, double qy, double qz);

// Pose from a 3x4 (or 4x4) row-major block. The rotation is kept as written (the KITTI devkit
// uses it as is) but must be orthonormal to 1e-3, otherwise it is not a pose.
Eigen::Isometry3d pose_from_matrix(const TextLines& lines, const Eigen::Matrix<double, 3, 4>& m);

}  // namespace slamperf::detail
