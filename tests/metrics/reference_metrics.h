// A deliberately straightforward re-implementation of the metrics, written from evo's and
// the KITTI devkit's definitions without sharing code with runner/metrics: brute-force association,
// explicit sums, general 4x4 inverses, the KITTI devkit's linear scans. The tests compare the
// library against it, and bench/eval measures the library's speed-up over it.
#pragma once
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>
#include <vector>

namespace slamperf::reference {

using Matrices = std::vector<Eigen::Matrix4d>;
using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

struct Stats {
  double rmse, mean, median, stddev, min, max;
};

inline Stats stats(std::vector<double> e) {
  Stats s{};
  const double n = static_cast<double>(e.size());
  double sum = 0, sq = 0;
  for (double v : e) sum += v, sq += v * v;
  s.mean = sum / n;
  s.rmse = std::sqrt(sq / n);
  double var = 0;
  for (double v : e) var += (v - s.mean) * (v - s.mean);
  s.stddev = std::sqrt(var / n);
  std::sort(e.begin(), e.end());
  s.min = e.front();
  s.max = e.back();
  s.median = e.size() % 2 ? e[e.size() / 2] : (e[e.size() / 2 - 1] + e[e.size() / 2]) / 2;
  return s;
}

// evo sync: from the shorter list (estimate on ties) to the argmin of the other, |dt| <= max.
// Returns (ref index, est index) pairs.
inline Pairs evo_associate(const std::vector<double>& ref, const std::vector<double>& est,
                           double max_diff, double offset) {
  const bool est_longer = est.size() > ref.size();
  const std::vector<double>& s = est_longer ? ref : est;
  std::vector<double> l = est_longer ? est : ref;
  for (double& t : l) t += est_longer ? offset : -offset;
  Pairs pairs;
  for (std::size_t k = 0; k < s.size(); ++k) {
    std::size_t best = 0;
    for (std::size_t m = 1; m < l.size(); ++m)
      if (std::fabs(l[m] - s[k]) < std::fabs(l[best] - s[k])) best = m;
    if (std::fabs(l[best] - s[k]) <= max_diff)
      pairs.emplace_back(est_longer ? k : best, est_longer ? best : k);
  }
  return pairs;
}

// Umeyama (1991) with evo's conventions; returns the 4x4 [cR | t] and the scale.
inline std::pair<Eigen::Matrix4d, double> umeyama(const Matrices& est, const Matrices& ref,
                                                  bool with_scale) {
  const double n = static_cast<double>(est.size());
  Eigen::Vector3d mx = Eigen::Vector3d::Zero(), my = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < est.size(); ++i) {
    mx += est[i].block<3, 1>(0, 3);
    my += ref[i].block<3, 1>(0, 3);
  }
  mx /= n;
  my /= n;
  double sigma = 0;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < est.size(); ++i) {
    const Eigen::Vector3d dx = est[i].block<3, 1>(0, 3) - mx;
    const Eigen::Vector3d dy = ref[i].block<3, 1>(0, 3) - my;
    sigma += dx.squaredNorm();
    cov += dy * dx.transpose();
  }
  sigma /= n;
  cov /= n;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) s(2, 2) = -1;
  const Eigen::Matrix3d r = svd.matrixU() * s * svd.matrixV().transpose();
  const double c = with_scale ? (svd.singularValues().asDiagonal() * s).trace() / sigma : 1.0;
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = c * r;
  t.topRightCorner<3, 1>() = my - c * r * mx;
  return {t, c};
}

// Sim(3) applied as evo does: scale the translations, then left-multiply [R t].
inline Matrices apply_sim3(const Matrices& est, const Eigen::Matrix4d& t, double c) {
  Eigen::Matrix4d rigid = t;
  rigid.topLeftCorner<3, 3>() /= c;
  Matrices out;
  for (Eigen::Matrix4d p : est) {
    p.block<3, 1>(0, 3) *= c;
    out.push_back(rigid * p);
  }
  return out;
}

inline std::vector<double> ape(const Matrices& ref, const Matrices& est) {
  std::vector<double> e;
  for (std::size_t i = 0; i < ref.size(); ++i)
    e.push_back((est[i].block<3, 1>(0, 3) - ref[i].block<3, 1>(0, 3)).norm());
  return e;
}

inline double angle_deg(const Eigen::Matrix3d& r) {
  const double c = std::clamp((r.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}

// RPE, consecutive frame pairs (0, Δ), (Δ, 2Δ), …; E = (Q_i⁻¹Q_j)⁻¹(P_i⁻¹P_j).
inline std::pair<std::vector<double>, std::vector<double>> rpe_frames(const Matrices& ref,
                                                                      const Matrices& est,
                                                                      std::size_t delta) {
  std::vector<double> trans, rot;
  for (std::size_t i = 0; i + delta < ref.size(); i += delta) {
    const std::size_t j = i + delta;
    const Eigen::Matrix4d e = (ref[i].inverse() * ref[j]).inverse() * (est[i].inverse() * est[j]);
    trans.push_back(e.block<3, 1>(0, 3).norm());
    rot.push_back(angle_deg(e.topLeftCorner<3, 3>()));
  }
  return {trans, rot};
}

// KITTI devkit evaluate_odometry.cpp, literally (float distances and errors, linear scans).
struct KittiSegment {
  float r_err, t_err, len;
};

inline std::vector<KittiSegment> kitti_devkit(const Matrices& gt, const Matrices& result) {
  std::vector<float> dist{0.0f};
  for (std::size_t i = 1; i < gt.size(); ++i) {
    float dx = static_cast<float>(gt[i - 1](0, 3) - gt[i](0, 3));
    float dy = static_cast<float>(gt[i - 1](1, 3) - gt[i](1, 3));
    float dz = static_cast<float>(gt[i - 1](2, 3) - gt[i](2, 3));
    dist.push_back(dist[i - 1] + std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  const float lengths[] = {100, 200, 300, 400, 500, 600, 700, 800};
  std::vector<KittiSegment> err;
  for (std::size_t first = 0; first < gt.size(); first += 10) {
    for (float len : lengths) {
      long last = -1;
      for (std::size_t i = first; i < dist.size(); ++i)
        if (dist[i] > dist[first] + len) {
          last = static_cast<long>(i);
          break;
        }
      if (last == -1) continue;
      const Eigen::Matrix4d delta_gt = gt[first].inverse() * gt[static_cast<std::size_t>(last)];
      const Eigen::Matrix4d delta_result =
          result[first].inverse() * result[static_cast<std::size_t>(last)];
      const Eigen::Matrix4d e = delta_result.inverse() * delta_gt;
      float a = static_cast<float>(e(0, 0)), b = static_cast<float>(e(1, 1)),
            c = static_cast<float>(e(2, 2));
      float d = static_cast<float>(0.5 * (a + b + c - 1.0));
      float r_err = std::acos(std::max(std::min(d, 1.0f), -1.0f));
      float ex = static_cast<float>(e(0, 3)), ey = static_cast<float>(e(1, 3)),
            ez = static_cast<float>(e(2, 3));
      float t_err = std::sqrt(ex * ex + ey * ey + ez * ez);
      err.push_back({r_err / len, t_err / len, len});
    }
  }
  return err;
}

// saveStats: float sums; returns (t_rel [%], r_rel [deg/100 m]).
inline std::pair<double, double> kitti_stats(const std::vector<KittiSegment>& err) {
  float t = 0, r = 0;
  for (const auto& e : err) t += e.t_err, r += e.r_err;
  const float num = static_cast<float>(err.size());
  return {100.0 * static_cast<double>(t / num),
          static_cast<double>(r / num) * 180.0 / std::numbers::pi * 100.0};
}

}  // namespace slamperf::reference
