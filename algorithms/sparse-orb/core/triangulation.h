// Triangulation of one point seen in two or more views (world-to-camera poses, pinhole
// pixels): the linear (DLT) solution by SVD, and the checks a new map point must pass before
// it is kept (ORB-SLAM2's): in front of both cameras, reprojected within the chi-square bound
// at each feature's pyramid level, and seen under enough parallax.
#pragma once

#include "camera.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <span>

namespace slamperf::sparse_orb {

struct TriangulationView {
  Eigen::Isometry3d T_cw;
  Eigen::Vector2d pixel;  // pinhole (undistorted) position
  double sigma2 = 1;      // variance of the position at the feature's level, px^2
};

struct TriangulationChecks {
  double chi2 = 5.991;               // per view, on the squared reprojection error / sigma2 (2 dof, 95 %)
  double max_parallax_cos = 0.9998;  // rays closer than about 1.1 degrees give no depth
};

// The point (world coordinates) whose projections best satisfy the views' linear constraints;
// false when the solution is at infinity or not finite.
bool triangulate_linear(const Camera& camera, std::span<const TriangulationView> views, Eigen::Vector3d& point);

// The cosine of the angle the two camera centres subtend at `point`.
double parallax_cos(const Eigen::Isometry3d& T_cw1, const Eigen::Isometry3d& T_cw2, const Eigen::Vector3d& point);

// triangulate_linear from two views, then the checks; `parallax` (optional) receives the cosine.
bool triangulate_checked(const Camera& camera, const TriangulationView& a, const TriangulationView& b,
                         const TriangulationChecks& checks, Eigen::Vector3d& point, double* parallax = nullptr);

}  // namespace slamperf::sparse_orb
