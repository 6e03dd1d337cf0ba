// Host-side geometry of the tracker, in double: the 6-DoF solve of one ICP iteration, the
// SE(3) exponential, and conversions to the float matrices the kernels take.
#pragma once

#include "kfusion_types.h"

#include <Eigen/Core>

namespace slamperf::kfusion {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// Solves J^T J xi = J^T e from the reduction sums; false when the system is singular.
bool solve_icp_step(const double (&sums)[Reduction::kSize], Vector6d& xi);

// exp of the twist (translation part first, then rotation), as a 4x4 rigid transform.
Eigen::Matrix4d se3_exp(const Vector6d& xi);

Mat4f to_mat4f(const Eigen::Matrix4d& m);
Eigen::Matrix4d to_matrix4d(const Mat4f& m);

// K as a 4x4 (maps camera-frame points to (u*z, v*z, z, 1)).
Eigen::Matrix4d camera_matrix(const Intrinsics& k);

// Inverse of a rigid transform.
Eigen::Matrix4d rigid_inverse(const Eigen::Matrix4d& T);

}  // namespace slamperf::kfusion
