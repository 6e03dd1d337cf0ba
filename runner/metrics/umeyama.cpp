#include "runner/metrics/umeyama.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "runner/common/error.h"

namespace slamperf::metrics {

Similarity umeyama_alignment(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y,
                             bool with_scale) {
  SLAMPERF_CHECK(x.cols() == y.cols());
  const double n = static_cast<double>(x.cols());
  const Eigen::Vector3d mean_x = x.rowwise().mean();
  const Eigen::Vector3d mean_y = y.rowwise().mean();
  const Eigen::Matrix3Xd dx = x.colwise() - mean_x;
  const Eigen::Matrix3Xd dy = y.colwise() - mean_y;
  const double sigma_x = dx.squaredNorm() / n;               // eq. 36
  const Eigen::Matrix3d cov_xy = (dy * dx.transpose()) / n;  // eq. 38

  // Finite inputs can still overflow here (a coordinate of 1e308 squared): say so rather than
  // let the SVD of an inf/NaN matrix report "collinear".
  if (!std::isfinite(sigma_x) || !cov_xy.allFinite() || !mean_x.allFinite() || !mean_y.allFinite())
    throw UserError("alignment: the positions are out of range (their spread is not finite after "
                    "computation; a coordinate near 1e308?)");
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov_xy, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d d = svd.singularValues();
  // Numerical rank. evo counts singular values above machine eps in absolute terms, which makes
  // the verdict on collinear input depend on rounding noise (it differed between x86-64 and
  // aarch64); relative to the largest singular value (numpy matrix_rank's tolerance) it does
  // not. For any non-degenerate trajectory both rules agree.
  const double tolerance =
      std::max(d(0) * 3.0, 1.0) * std::numeric_limits<double>::epsilon();
  int rank = 0;
  for (int k = 0; k < 3; ++k) rank += d(k) > tolerance;
  if (rank < 2)
    throw UserError("degenerate alignment: the " + std::to_string(x.cols()) +
                    " matched positions are collinear or coincide (covariance rank " +
                    std::to_string(rank) + " < 2); use --align none or origin");

  Eigen::Matrix3d s = Eigen::Matrix3d::Identity();  // eq. 39
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) s(2, 2) = -1;
  Similarity result;
  result.rotation = svd.matrixU() * s * svd.matrixV().transpose();  // eq. 40
  result.scale = with_scale ? (d.asDiagonal() * s).trace() / sigma_x : 1.0;  // eq. 42
  result.translation = mean_y - result.scale * (result.rotation * mean_x);  // eq. 41
  return result;
}

}  // namespace slamperf::metrics
