// Lens models of slamperf's camera description (slamperf_distortion_model): none,
// radial-tangential (k1 k2 p1 p2 k3, OpenCV's order) and equidistant (Kannala-Brandt k1..k4,
// OpenCV's fisheye). Distortion maps a normalised pinhole point (x/z, y/z) to the normalised
// point the lens images it at; undistortion inverts it iteratively.
#pragma once

#include <slamperf/plugin.h>

#include <Eigen/Core>
#include <Eigen/LU>

#include <array>
#include <string>

namespace slamperf::sparse_orb {

struct LensModel {
  slamperf_distortion_model model = SLAMPERF_DISTORTION_NONE;
  std::array<double, 5> k{};  // radtan: k1 k2 p1 p2 k3; equidistant: k1 k2 k3 k4 (k[4] unused)

  bool distorted() const;
  // Normalised pinhole point -> normalised distorted point. Equidistant: points at or behind
  // 90 degrees off the axis are outside its domain (`z` carries the ray's depth sign).
  Eigen::Vector2d distort(const Eigen::Vector2d& pinhole) const;
  // The inverse; false when the iteration does not converge (a point outside the lens' image).
  bool undistort(const Eigen::Vector2d& distorted, Eigen::Vector2d& pinhole) const;
};

// The model of a camera as the SDK describes it; throws std::invalid_argument naming `what` for
// an unknown model or non-finite coefficients.
LensModel lens_model(const slamperf_camera_info& camera, const std::string& what);

}  // namespace slamperf::sparse_orb
