#include "triangulation.h"

#include <Eigen/SVD>

#include <cmath>

namespace slamperf::sparse_orb {

namespace {

constexpr int kBoundedViews = 8;

// A's rows in `Matrix` (with room for 2 rows a view), then X from its SVD.
template <class Matrix>
bool triangulate_with(const Camera& camera, std::span<const TriangulationView> views, Eigen::Vector3d& point) {
  // Each view gives x P3 - P1 = 0 and y P3 - P2 = 0 with P = [R | t] and (x, y) normalised.
  Matrix A(2 * static_cast<Eigen::Index>(views.size()), 4);
  for (size_t k = 0; k < views.size(); ++k) {
    const TriangulationView& v = views[k];
    const double x = (v.pixel.x() - camera.cx) / camera.fx, y = (v.pixel.y() - camera.cy) / camera.fy;
    Eigen::Matrix<double, 3, 4> P = v.T_cw.matrix().topRows<3>();
    const auto r = static_cast<Eigen::Index>(2 * k);
    A.row(r) = x * P.row(2) - P.row(0);
    A.row(r + 1) = y * P.row(2) - P.row(1);
  }
  const Eigen::JacobiSVD<Matrix> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d X = svd.matrixV().col(3);
  if (!X.allFinite() || std::abs(X[3]) < 1e-12 * X.head<3>().norm()) return false;
  point = X.head<3>() / X[3];
  return point.allFinite();
}

}  // namespace

bool triangulate_linear(const Camera& camera, std::span<const TriangulationView> views, Eigen::Vector3d& point) {
  if (views.size() < 2) return false;
  // Up to kBoundedViews views the matrix lives on the stack: no heap allocation per point.
  if (views.size() <= static_cast<size_t>(kBoundedViews))
    return triangulate_with<Eigen::Matrix<double, Eigen::Dynamic, 4, 0, 2 * kBoundedViews, 4>>(camera, views, point);
  return triangulate_with<Eigen::MatrixXd>(camera, views, point);
}

double parallax_cos(const Eigen::Isometry3d& T_cw1, const Eigen::Isometry3d& T_cw2, const Eigen::Vector3d& point) {
  const Eigen::Vector3d r1 = point - T_cw1.inverse().translation();
  const Eigen::Vector3d r2 = point - T_cw2.inverse().translation();
  return r1.dot(r2) / (r1.norm() * r2.norm());
}

bool triangulate_checked(const Camera& camera, const TriangulationView& a, const TriangulationView& b,
                         const TriangulationChecks& checks, Eigen::Vector3d& point, double* parallax) {
  const TriangulationView views[2] = {a, b};
  if (!triangulate_linear(camera, views, point)) return false;
  const double cos = parallax_cos(a.T_cw, b.T_cw, point);
  if (parallax) *parallax = cos;
  if (!(cos < checks.max_parallax_cos)) return false;
  for (const TriangulationView& v : views) {
    const Eigen::Vector3d p_c = v.T_cw * point;
    if (!(p_c.z() > 0)) return false;
    const Eigen::Vector2d e = camera.project(p_c) - v.pixel;
    if (!(e.squaredNorm() < checks.chi2 * v.sigma2)) return false;
  }
  return true;
}

}  // namespace slamperf::sparse_orb
