#include "two_view_initialiser.h"

#include "triangulation.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace slamperf::sparse_orb {
namespace {

// ORB-SLAM2's bounds: chi-square at 95 % for 2 dof (transfer to a point) and 1 dof (distance
// to a line); a point inside scores the 2-dof bound less its chi-square, so the two models'
// scores compare.
constexpr double kChi2TwoDof = 5.991, kChi2OneDof = 3.841;
// Reconstruction: reprojection within 2 sigma, and rays further apart than this count for parallax.
constexpr double kReprojectionChi2 = 4.0, kParallaxCos = 0.99998;
constexpr size_t kParallaxRank = 50;

using Matrix3 = Eigen::Matrix3d;

Eigen::Vector2d transfer(const Matrix3& H, const Eigen::Vector2d& p) {
  const Eigen::Vector3d q = H * p.homogeneous();
  return q.hnormalized();
}

double line_distance2(const Eigen::Vector3d& line, const Eigen::Vector2d& p) {
  const double num = line.dot(p.homogeneous());
  return num * num / (line.x() * line.x() + line.y() * line.y());
}

// Symmetric transfer score of a homography (ref -> cur) over all correspondences; `inlier` per one.
double score_homography(const Matrix3& H, const std::vector<Eigen::Vector2d>& ref,
                        const std::vector<Eigen::Vector2d>& cur, const std::vector<double>& inv_sigma2,
                        std::vector<uint8_t>& inlier) {
  const Matrix3 H_inv = H.inverse();
  double score = 0;
  inlier.assign(ref.size(), 0);
  for (size_t k = 0; k < ref.size(); ++k) {
    const double forward = (transfer(H, ref[k]) - cur[k]).squaredNorm() * inv_sigma2[k];
    const double backward = (transfer(H_inv, cur[k]) - ref[k]).squaredNorm() * inv_sigma2[k];
    if (!(forward <= kChi2TwoDof && backward <= kChi2TwoDof)) continue;
    score += (kChi2TwoDof - forward) + (kChi2TwoDof - backward);
    inlier[k] = 1;
  }
  return score;
}

// The same for a fundamental matrix (cur^T F ref = 0): distances to the epipolar lines.
double score_fundamental(const Matrix3& F, const std::vector<Eigen::Vector2d>& ref,
                         const std::vector<Eigen::Vector2d>& cur, const std::vector<double>& inv_sigma2,
                         std::vector<uint8_t>& inlier) {
  double score = 0;
  inlier.assign(ref.size(), 0);
  for (size_t k = 0; k < ref.size(); ++k) {
    const double in_cur = line_distance2(F * ref[k].homogeneous(), cur[k]) * inv_sigma2[k];
    const double in_ref = line_distance2(F.transpose() * cur[k].homogeneous(), ref[k]) * inv_sigma2[k];
    if (!(in_cur <= kChi2OneDof && in_ref <= kChi2OneDof)) continue;
    score += (kChi2TwoDof - in_cur) + (kChi2TwoDof - in_ref);
    inlier[k] = 1;
  }
  return score;
}

struct Hypothesis {
  Eigen::Isometry3d T_cur_ref = Eigen::Isometry3d::Identity();
  int good = 0;
  double parallax_deg = 0;
  std::vector<Eigen::Vector3d> points;
  std::vector<uint8_t> good_point;
};

// ORB-SLAM2's CheckRT: triangulates the inliers under one motion hypothesis.
Hypothesis check_motion(const Camera& camera, const Matrix3& R, const Eigen::Vector3d& t,
                        const std::vector<Eigen::Vector2d>& ref, const std::vector<Eigen::Vector2d>& cur,
                        const std::vector<double>& sigma2, const std::vector<uint8_t>& inlier) {
  Hypothesis h;
  h.T_cur_ref.linear() = R;
  h.T_cur_ref.translation() = t.normalized();
  h.points.assign(ref.size(), Eigen::Vector3d::Zero());
  h.good_point.assign(ref.size(), 0);
  std::vector<double> cosines;
  TriangulationView views[2];
  views[0].T_cw = Eigen::Isometry3d::Identity();
  views[1].T_cw = h.T_cur_ref;
  for (size_t k = 0; k < ref.size(); ++k) {
    if (!inlier[k]) continue;
    views[0].pixel = ref[k];
    views[1].pixel = cur[k];
    Eigen::Vector3d X;
    if (!triangulate_linear(camera, views, X)) continue;
    const double cos = parallax_cos(views[0].T_cw, views[1].T_cw, X);
    bool ok = true;
    for (const TriangulationView& v : views) {
      const Eigen::Vector3d p_c = v.T_cw * X;
      // A point at near-infinite distance may come out behind; it only fails when it has parallax.
      if (p_c.z() <= 0 && cos < kParallaxCos) ok = false;
      if (ok && (camera.project(p_c) - v.pixel).squaredNorm() > kReprojectionChi2 * sigma2[k]) ok = false;
    }
    if (!ok) continue;
    cosines.push_back(cos);
    ++h.good;
    h.points[k] = X;
    h.good_point[k] = cos < kParallaxCos ? 1 : 0;
  }
  if (!cosines.empty()) {
    std::sort(cosines.begin(), cosines.end());
    const double c = cosines[std::min(kParallaxRank, cosines.size() - 1)];
    h.parallax_deg = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  }
  return h;
}

int count_of(const std::vector<uint8_t>& flags) { return static_cast<int>(std::count(flags.begin(), flags.end(), 1)); }

}  // namespace

std::vector<InitialMatch> match_for_initialisation(const Frame& ref, const Frame& cur, const TwoViewSettings& settings) {
  std::vector<int> best_for_cur(cur.size(), -1), best_distance(cur.size(), std::numeric_limits<int>::max());
  std::vector<int> nearby;
  for (size_t i = 0; i < ref.size(); ++i) {
    const int level = ref.features.keys[i].octave;
    cur.features_in_area(ref.points[i].x, ref.points[i].y, settings.window, level, level, nearby);
    int best = std::numeric_limits<int>::max(), second = best, best_j = -1;
    for (int j : nearby) {
      const int d = hamming(ref.features.descriptors[i], cur.features.descriptors[static_cast<size_t>(j)]);
      if (d < best) {
        second = best;
        best = d;
        best_j = j;
      } else if (d < second) {
        second = d;
      }
    }
    if (best_j < 0 || best > settings.max_distance || best >= settings.ratio * second) continue;
    const auto j = static_cast<size_t>(best_j);
    if (best >= best_distance[j]) continue;  // the current feature keeps its better match
    best_distance[j] = best;
    best_for_cur[j] = static_cast<int>(i);
  }
  std::vector<InitialMatch> matches;
  for (size_t j = 0; j < cur.size(); ++j)
    if (best_for_cur[j] >= 0) matches.push_back({best_for_cur[j], static_cast<int>(j)});
  return matches;
}

TwoViewResult reconstruct_two_view(const Camera& camera, const std::vector<Eigen::Vector2d>& ref,
                                   const std::vector<Eigen::Vector2d>& cur, const std::vector<double>& sigma2,
                                   const TwoViewSettings& settings) {
  TwoViewResult result;
  const size_t n = ref.size();
  if (n < 8 || cur.size() != n || sigma2.size() != n) {
    result.reason = "fewer than 8 correspondences";
    return result;
  }
  std::vector<cv::Point2d> ref_cv(n), cur_cv(n);
  std::vector<double> inv_sigma2(n), model_sigma2(n);
  for (size_t k = 0; k < n; ++k) {
    ref_cv[k] = {ref[k].x(), ref[k].y()};
    cur_cv[k] = {cur[k].x(), cur[k].y()};
    model_sigma2[k] = settings.sigma * settings.sigma * sigma2[k];
    inv_sigma2[k] = 1.0 / model_sigma2[k];
  }
  const double threshold = settings.sigma * std::sqrt(kChi2OneDof);
  const cv::Mat H_cv = cv::findHomography(ref_cv, cur_cv, cv::RANSAC, settings.sigma * std::sqrt(kChi2TwoDof),
                                          cv::noArray(), settings.ransac_iterations, 0.999);
  const cv::Mat F_cv = cv::findFundamentalMat(ref_cv, cur_cv, cv::FM_RANSAC, threshold, 0.999,
                                              settings.ransac_iterations);
  Matrix3 H = Matrix3::Zero(), F = Matrix3::Zero();
  std::vector<uint8_t> h_inlier(n, 0), f_inlier(n, 0);
  double s_h = 0, s_f = 0;
  if (H_cv.rows == 3 && H_cv.cols == 3) {
    cv::cv2eigen(H_cv, H);
    if (H.allFinite() && std::abs(H.determinant()) > 1e-12) s_h = score_homography(H, ref, cur, inv_sigma2, h_inlier);
  }
  if (F_cv.rows == 3 && F_cv.cols == 3) {  // the 7-point solver may return up to three stacked
    cv::cv2eigen(F_cv, F);
    if (F.allFinite()) s_f = score_fundamental(F, ref, cur, inv_sigma2, f_inlier);
  }
  if (s_h + s_f <= 0) {
    result.reason = "neither a homography nor a fundamental matrix fits";
    return result;
  }
  result.score_ratio = s_h / (s_h + s_f);
  result.homography = result.score_ratio > settings.homography_ratio;
  const std::vector<uint8_t>& inlier = result.homography ? h_inlier : f_inlier;
  result.inliers = count_of(inlier);

  Eigen::Matrix3d K;
  K << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1;
  cv::Mat K_cv;
  cv::eigen2cv(K, K_cv);
  std::vector<Hypothesis> hypotheses;
  auto add = [&](const cv::Mat& R_cv, const cv::Mat& t_cv) {
    Matrix3 R;
    Eigen::Vector3d t;
    cv::cv2eigen(R_cv, R);
    cv::cv2eigen(t_cv, t);
    if (t.norm() < 1e-12) return;  // no translation: nothing to triangulate
    hypotheses.push_back(check_motion(camera, R, t, ref, cur, model_sigma2, inlier));
  };
  if (result.homography) {
    std::vector<cv::Mat> rotations, translations, normals;
    cv::decomposeHomographyMat(H_cv, K_cv, rotations, translations, normals);
    for (size_t s = 0; s < rotations.size(); ++s) add(rotations[s], translations[s]);
  } else {
    const Matrix3 E = K.transpose() * F * K;
    cv::Mat E_cv, R1, R2, t;
    cv::eigen2cv(E, E_cv);
    cv::decomposeEssentialMat(E_cv, R1, R2, t);
    for (const cv::Mat& R : {R1, R2})
      for (double sign : {1.0, -1.0}) add(R, sign * t);
  }
  if (hypotheses.empty()) {
    result.reason = "the model has no motion with a translation";
    return result;
  }
  std::sort(hypotheses.begin(), hypotheses.end(), [](const Hypothesis& a, const Hypothesis& b) { return a.good > b.good; });
  const Hypothesis& best = hypotheses.front();
  const int second = hypotheses.size() > 1 ? hypotheses[1].good : 0;
  const int min_good = std::max(static_cast<int>(0.9 * result.inliers), settings.min_triangulated);
  // ORB-SLAM2's acceptance: clearly one motion explains the matches, with enough points and parallax.
  const bool clear = result.homography ? second < 0.75 * best.good : second <= 0.7 * best.good;
  result.triangulated = count_of(best.good_point);
  result.parallax_deg = best.parallax_deg;
  if (!clear) result.reason = "two motions explain the matches alike";
  else if (best.good < min_good) result.reason = "too few points triangulate";
  else if (best.parallax_deg < settings.min_parallax_deg) result.reason = "too little parallax";
  else if (result.triangulated < settings.min_triangulated) result.reason = "too few points with parallax";
  if (!result.reason.empty()) return result;

  std::vector<double> depths;
  for (size_t k = 0; k < n; ++k)
    if (best.good_point[k]) depths.push_back(best.points[k].z());
  std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2), depths.end());
  const double median = depths[depths.size() / 2];
  if (!(median > 0)) {
    result.reason = "the median depth is not positive";
    return result;
  }
  result.T_cur_ref = best.T_cur_ref;
  result.T_cur_ref.translation() /= median;
  result.points = best.points;
  for (auto& p : result.points) p /= median;
  result.good = best.good_point;
  result.ok = true;
  return result;
}

}  // namespace slamperf::sparse_orb
