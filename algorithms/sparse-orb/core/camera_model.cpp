#include "camera_model.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slamperf::sparse_orb {
namespace {

constexpr int kMaxIterations = 30;
constexpr double kTolerance = 1e-12;  // normalised units (about 1e-9 px)

Eigen::Vector2d radtan(const std::array<double, 5>& k, const Eigen::Vector2d& p) {
  const double x = p.x(), y = p.y(), r2 = x * x + y * y;
  const double radial = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
  return {x * radial + 2 * k[2] * x * y + k[3] * (r2 + 2 * x * x),
          y * radial + k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y};
}

// Jacobian of radtan() with respect to the pinhole point.
Eigen::Matrix2d radtan_jacobian(const std::array<double, 5>& k, const Eigen::Vector2d& p) {
  const double x = p.x(), y = p.y(), r2 = x * x + y * y;
  const double radial = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
  const double d_radial = k[0] + r2 * (2 * k[1] + 3 * r2 * k[4]);  // d radial / d r2
  Eigen::Matrix2d J;
  J(0, 0) = radial + 2 * x * x * d_radial + 2 * k[2] * y + 6 * k[3] * x;
  J(0, 1) = 2 * x * y * d_radial + 2 * k[2] * x + 2 * k[3] * y;
  J(1, 0) = 2 * x * y * d_radial + 2 * k[2] * x + 2 * k[3] * y;
  J(1, 1) = radial + 2 * y * y * d_radial + 6 * k[2] * y + 2 * k[3] * x;
  return J;
}

double theta_d(const std::array<double, 5>& k, double theta) {
  const double t2 = theta * theta;
  return theta * (1 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
}

}  // namespace

bool LensModel::distorted() const {
  if (model == SLAMPERF_DISTORTION_NONE) return false;
  for (double c : k)
    if (c != 0) return true;
  return false;
}

Eigen::Vector2d LensModel::distort(const Eigen::Vector2d& p) const {
  if (model == SLAMPERF_DISTORTION_RADTAN) return radtan(k, p);
  if (model == SLAMPERF_DISTORTION_EQUIDISTANT) {
    const double r = p.norm();
    if (r < 1e-15) return p;
    return p * (theta_d(k, std::atan(r)) / r);
  }
  return p;
}

bool LensModel::undistort(const Eigen::Vector2d& d, Eigen::Vector2d& p) const {
  if (!distorted()) {
    p = d;
    return true;
  }
  if (model == SLAMPERF_DISTORTION_EQUIDISTANT) {
    // Solve theta_d(theta) = |d| by Newton's method, then scale along the same direction.
    const double rd = d.norm();
    if (rd < 1e-15) {
      p = d;
      return true;
    }
    double theta = rd;
    for (int i = 0; i < kMaxIterations; ++i) {
      const double t2 = theta * theta;
      const double f = theta_d(k, theta) - rd;
      const double df = 1 + t2 * (3 * k[0] + t2 * (5 * k[1] + t2 * (7 * k[2] + t2 * 9 * k[3])));
      if (!(std::abs(df) > 1e-12)) return false;
      const double step = f / df;
      theta -= step;
      if (std::abs(step) < kTolerance) break;
    }
    if (!(theta >= 0 && theta < std::numbers::pi / 2) || std::abs(theta_d(k, theta) - rd) > 1e-9) return false;
    p = d * (std::tan(theta) / rd);
    return true;
  }
  // Radial-tangential: Newton's method on radtan(p) = d from p = d.
  p = d;
  for (int i = 0; i < kMaxIterations; ++i) {
    const Eigen::Vector2d f = radtan(k, p) - d;
    if (f.squaredNorm() < kTolerance * kTolerance) return true;
    const Eigen::Matrix2d J = radtan_jacobian(k, p);
    const double det = J.determinant();
    if (!(std::abs(det) > 1e-12)) return false;
    p -= J.inverse() * f;
    if (!p.allFinite()) return false;
  }
  return (radtan(k, p) - d).norm() < 1e-9;
}

LensModel lens_model(const slamperf_camera_info& c, const std::string& what) {
  LensModel m;
  if (c.distortion_model == SLAMPERF_DISTORTION_NONE) return m;
  if (c.distortion_model != SLAMPERF_DISTORTION_RADTAN && c.distortion_model != SLAMPERF_DISTORTION_EQUIDISTANT)
    throw std::invalid_argument("camera '" + what + "': unknown distortion model " +
                                std::to_string(c.distortion_model));
  m.model = static_cast<slamperf_distortion_model>(c.distortion_model);
  const size_t n = m.model == SLAMPERF_DISTORTION_RADTAN ? 5 : 4;
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(c.distortion[i]))
      throw std::invalid_argument("camera '" + what + "': distortion coefficient " + std::to_string(i) +
                                  " is not finite");
    m.k[i] = c.distortion[i];
  }
  return m;
}

}  // namespace slamperf::sparse_orb
