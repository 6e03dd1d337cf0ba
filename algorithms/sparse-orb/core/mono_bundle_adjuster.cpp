#include "mono_bundle_adjuster.h"

#include "pose_optimizer.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>
#include <unordered_map>

namespace slamperf::sparse_orb {
namespace {

using Matrix63 = Eigen::Matrix<double, 6, 3>;
using Matrix23 = Eigen::Matrix<double, 2, 3>;
using Matrix26 = Eigen::Matrix<double, 2, 6>;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

struct Problem {
  std::vector<int> keyframes;            // all keyframes involved
  std::unordered_map<int, int> pose_of;  // optimised keyframe id -> pose block
  std::vector<int> points;               // point ids with at least two observations
};

double huber_weight(double chi2, double delta2, bool robust) {
  return !robust || chi2 <= delta2 ? 1 : std::sqrt(delta2 / chi2);
}
double huber_cost(double chi2, double delta2, bool robust) {
  return !robust || chi2 <= delta2 ? chi2 : 2 * std::sqrt(chi2 * delta2) - delta2;
}

bool residual(const Camera& camera, const Eigen::Isometry3d& T, const Eigen::Vector3d& X, const BundleObservation& o,
              Eigen::Vector2d& r, Eigen::Vector3d& p_c) {
  p_c = T * X;
  if (!(p_c.z() > 1e-6)) return false;
  r = camera.project(p_c) - o.pixel;
  return true;
}

double cost_of(const Camera& camera, const std::vector<Eigen::Isometry3d>& poses, const Map& map,
               const std::vector<Eigen::Vector3d>& X, const Problem& pb,
               const std::vector<std::vector<BundleObservation>>& obs, double delta2, bool robust) {
  double cost = 0;
  Eigen::Vector2d r;
  Eigen::Vector3d p_c;
  for (size_t l = 0; l < pb.points.size(); ++l)
    for (const BundleObservation& o : obs[static_cast<size_t>(pb.points[l])]) {
      const auto it = pb.pose_of.find(o.keyframe);
      const Eigen::Isometry3d& T = it != pb.pose_of.end() ? poses[static_cast<size_t>(it->second)]
                                                          : map.keyframes[static_cast<size_t>(o.keyframe)].T_cw;
      cost += residual(camera, T, X[l], o, r, p_c) ? huber_cost(r.squaredNorm() * o.inv_sigma2, delta2, robust)
                                                   : huber_cost(4 * delta2, delta2, true);
    }
  return cost;
}

// Levenberg-Marquardt over the poses in pb.pose_of and the points in pb.points.
void solve(const Camera& camera, Map& map, const Problem& pb, const std::vector<std::vector<BundleObservation>>& obs,
           const BundleSettings& s, bool robust) {
  const size_t P = pb.pose_of.size(), L = pb.points.size();
  std::vector<Eigen::Isometry3d> poses(P);
  for (const auto& [id, k] : pb.pose_of) poses[static_cast<size_t>(k)] = map.keyframes[static_cast<size_t>(id)].T_cw;
  std::vector<Eigen::Vector3d> X(L);
  for (size_t l = 0; l < L; ++l) X[l] = map.points[static_cast<size_t>(pb.points[l])].position;
  double lambda = 1e-3;
  double cost = cost_of(camera, poses, map, X, pb, obs, s.chi2, robust);
  const auto n = static_cast<Eigen::Index>(6 * P);
  Eigen::MatrixXd S(n, n);
  Eigen::VectorXd g(n);
  std::vector<Eigen::Matrix3d> H_ll(L);
  std::vector<Eigen::Vector3d> b_l(L);
  std::vector<std::vector<std::pair<int, Matrix63>>> H_pl(L);  // per point: (pose block, 6x3)
  Eigen::MatrixXd H_pp(n, n);
  Eigen::VectorXd b_p(n);
  for (int it = 0; it < s.iterations; ++it) {
    H_pp.setZero();
    b_p.setZero();
    for (size_t l = 0; l < L; ++l) {
      H_ll[l].setZero();
      b_l[l].setZero();
      H_pl[l].clear();
      for (const BundleObservation& o : obs[static_cast<size_t>(pb.points[l])]) {
        const auto found = pb.pose_of.find(o.keyframe);
        const bool free = found != pb.pose_of.end();
        const Eigen::Isometry3d& T = free ? poses[static_cast<size_t>(found->second)]
                                          : map.keyframes[static_cast<size_t>(o.keyframe)].T_cw;
        Eigen::Vector2d r;
        Eigen::Vector3d p;
        if (!residual(camera, T, X[l], o, r, p)) continue;
        const double w = huber_weight(r.squaredNorm() * o.inv_sigma2, s.chi2, robust) * o.inv_sigma2;
        const double z_inv = 1 / p.z();
        Matrix23 J_p;
        J_p << camera.fx * z_inv, 0, -camera.fx * p.x() * z_inv * z_inv, 0, camera.fy * z_inv,
            -camera.fy * p.y() * z_inv * z_inv;
        const Matrix23 J_X = J_p * T.linear();
        H_ll[l].noalias() += w * J_X.transpose() * J_X;
        b_l[l].noalias() += w * J_X.transpose() * r;
        if (!free) continue;
        Matrix26 J_xi;
        J_xi.leftCols<3>() = J_p;
        J_xi.rightCols<3>() = -J_p * skew(p);
        const auto k = static_cast<Eigen::Index>(6 * found->second);
        H_pp.block<6, 6>(k, k).noalias() += w * J_xi.transpose() * J_xi;
        b_p.segment<6>(k).noalias() += w * J_xi.transpose() * r;
        H_pl[l].emplace_back(found->second, w * J_xi.transpose() * J_X);
      }
    }
    // Damped Schur complement on the poses; then the points from the pose step.
    S = H_pp;
    g = b_p;
    for (Eigen::Index i = 0; i < n; ++i) S(i, i) += lambda * (1 + H_pp(i, i));
    std::vector<Eigen::Matrix3d> H_ll_inv(L);
    for (size_t l = 0; l < L; ++l) {
      Eigen::Matrix3d H = H_ll[l];
      for (int i = 0; i < 3; ++i) H(i, i) += lambda * (1 + H_ll[l](i, i));
      H_ll_inv[l] = H.inverse();
      if (!H_ll_inv[l].allFinite()) H_ll_inv[l].setZero();
      for (const auto& [a, Wa] : H_pl[l]) {
        const Matrix63 WaHinv = Wa * H_ll_inv[l];
        g.segment<6>(6 * a) -= WaHinv * b_l[l];
        for (const auto& [c, Wc] : H_pl[l]) S.block<6, 6>(6 * a, 6 * c).noalias() -= WaHinv * Wc.transpose();
      }
    }
    const Eigen::VectorXd dp = P > 0 ? Eigen::VectorXd(S.ldlt().solve(-g)) : Eigen::VectorXd();
    if (!dp.allFinite()) break;
    std::vector<Eigen::Isometry3d> new_poses = poses;
    for (size_t k = 0; k < P; ++k)
      new_poses[k] = apply_update(poses[k], dp.segment<6>(static_cast<Eigen::Index>(6 * k)));
    std::vector<Eigen::Vector3d> new_X = X;
    for (size_t l = 0; l < L; ++l) {
      Eigen::Vector3d rhs = b_l[l];
      for (const auto& [a, Wa] : H_pl[l]) rhs.noalias() += Wa.transpose() * dp.segment<6>(6 * a);
      new_X[l] = X[l] - H_ll_inv[l] * rhs;
    }
    const double new_cost = cost_of(camera, new_poses, map, new_X, pb, obs, s.chi2, robust);
    if (new_cost < cost) {
      const bool converged = cost - new_cost < 1e-6 * cost;
      poses.swap(new_poses);
      X.swap(new_X);
      cost = new_cost;
      lambda = std::max(lambda / 10, 1e-9);
      if (converged) break;
    } else {
      lambda *= 10;
      if (lambda > 1e8) break;
    }
  }
  for (const auto& [id, k] : pb.pose_of) map.keyframes[static_cast<size_t>(id)].T_cw = poses[static_cast<size_t>(k)];
  for (size_t l = 0; l < L; ++l) map.points[static_cast<size_t>(pb.points[l])].position = X[l];
}

}  // namespace

int bundle_adjust_local(const Camera& camera, Map& map, std::vector<std::vector<BundleObservation>>& observations,
                        const BundleSettings& settings) {
  const int count = static_cast<int>(map.keyframes.size());
  if (count < 2) return 0;
  Problem pb;
  const int first = std::max(0, count - settings.window);
  std::vector<uint8_t> in_window(static_cast<size_t>(count), 0);
  for (int k = first; k < count; ++k) in_window[static_cast<size_t>(k)] = 1;
  // The points of the window's keyframes, each once.
  std::vector<uint8_t> taken(map.points.size(), 0);
  bool fixed_outside = false;
  for (int k = first; k < count; ++k)
    for (int id : map.keyframes[static_cast<size_t>(k)].points) {
      const auto i = static_cast<size_t>(id);
      if (taken[i] || map.points[i].bad || i >= observations.size() || observations[i].size() < 2) continue;
      taken[i] = 1;
      pb.points.push_back(id);
      for (const BundleObservation& o : observations[i]) fixed_outside |= !in_window[static_cast<size_t>(o.keyframe)];
    }
  // The gauge: keyframes outside the window that observe its points stay; without any, the
  // window's first does (and the scale stays free, held by the damping).
  const int free_from = fixed_outside ? first : first + 1;
  for (int k = free_from; k < count; ++k) pb.pose_of.emplace(k, static_cast<int>(pb.pose_of.size()));
  solve(camera, map, pb, observations, settings, true);
  // Gate the observations on the refined map, then refine once more without the kernel.
  int kept = 0;
  for (int id : pb.points) {
    auto& obs = observations[static_cast<size_t>(id)];
    const Eigen::Vector3d& X = map.points[static_cast<size_t>(id)].position;
    std::erase_if(obs, [&](const BundleObservation& o) {
      Eigen::Vector2d r;
      Eigen::Vector3d p;
      return !residual(camera, map.keyframes[static_cast<size_t>(o.keyframe)].T_cw, X, o, r, p) ||
             r.squaredNorm() * o.inv_sigma2 > settings.chi2;
    });
    if (obs.size() < 2) map.points[static_cast<size_t>(id)].bad = true;
    kept += static_cast<int>(obs.size());
  }
  std::erase_if(pb.points, [&](int id) { return map.points[static_cast<size_t>(id)].bad; });
  solve(camera, map, pb, observations, settings, false);
  return kept;
}

}  // namespace slamperf::sparse_orb
