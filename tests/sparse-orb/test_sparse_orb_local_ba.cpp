// Local BA: the residual's pose and point Jacobians against central finite differences, and a
// synthetic window (8 keyframes on an arc, 300 points, exact observations) recovered from
// perturbed poses and points with the fixed keyframes holding the gauge, also with gross
// outliers among the observations; and the local mapping step on a map built from it: the
// covisible window moves, the rest holds still, outlier observations leave the map.
#include "local_bundle_adjuster.h"
#include "local_mapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace slamperf::sparse_orb {
namespace {

const Camera kCamera(640, 480, 525, 525, 319.5, 239.5, 0.08);
constexpr double kSigma = 0.2;  // the disparity's, of the keypoint's

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, -0.4).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  return T;
}

void check_jacobians(bool stereo) {
  const Eigen::Isometry3d T = some_pose();
  const Eigen::Vector3d X = T.inverse() * Eigen::Vector3d(0.4, -0.3, 2.1);
  BaObservation o;
  o.u = 400;
  o.v = 200;
  o.u_right = stereo ? 380 : -1;
  Eigen::Vector3d r;
  Eigen::Matrix<double, 3, 6> Jc;
  Eigen::Matrix3d Jx;
  ASSERT_TRUE(ba_residual(o, kCamera, T, X, kSigma, r, &Jc, &Jx));
  const double h = 1e-6;
  const auto expect_column = [&](const Eigen::Vector3d& numeric, const Eigen::Vector3d& analytic, const char* what,
                                 int k) {
    for (int row = 0; row < 3; ++row)
      EXPECT_NEAR(analytic[row], numeric[row], 1e-4 * (1 + std::abs(numeric[row])))
          << what << " row " << row << " column " << k << (stereo ? " stereo" : " mono");
  };
  for (int k = 0; k < 6; ++k) {
    Vector6d xi = Vector6d::Zero();
    xi[k] = h;
    Eigen::Vector3d rp, rm;
    ASSERT_TRUE(ba_residual(o, kCamera, apply_update(T, xi), X, kSigma, rp, nullptr, nullptr));
    ASSERT_TRUE(ba_residual(o, kCamera, apply_update(T, -xi), X, kSigma, rm, nullptr, nullptr));
    expect_column((rp - rm) / (2 * h), Jc.col(k), "pose", k);
  }
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d dx = Eigen::Vector3d::Unit(k) * h;
    Eigen::Vector3d rp, rm;
    ASSERT_TRUE(ba_residual(o, kCamera, T, X + dx, kSigma, rp, nullptr, nullptr));
    ASSERT_TRUE(ba_residual(o, kCamera, T, X - dx, kSigma, rm, nullptr, nullptr));
    expect_column((rp - rm) / (2 * h), Jx.col(k), "point", k);
  }
  if (!stereo) {
    EXPECT_EQ(Jc.row(2).norm(), 0);
    EXPECT_EQ(Jx.row(2).norm(), 0);
  }
}

TEST(LocalBundleAdjuster, JacobiansMatchFiniteDifferencesForMonoObservations) { check_jacobians(false); }

TEST(LocalBundleAdjuster, JacobiansMatchFiniteDifferencesForStereoObservations) { check_jacobians(true); }

TEST(LocalBundleAdjuster, TheThirdResidualIsTheDisparityOverItsSigma) {
  // A keypoint 0.4 px off in u with u_R off the same way (its disparity exact) is off in u only;
  // a disparity 0.1 px short is off by 0.1 / sigma in the third row and nowhere else.
  const Eigen::Vector3d X(0.3, -0.2, 2.5);
  const Eigen::Vector2d uv = kCamera.project(X);
  const double disparity = kCamera.bf / X.z();
  BaObservation o;
  o.u = uv.x() + 0.4;
  o.v = uv.y();
  o.u_right = uv.x() + 0.4 - disparity;
  Eigen::Vector3d r;
  ASSERT_TRUE(ba_residual(o, kCamera, Eigen::Isometry3d::Identity(), X, kSigma, r, nullptr, nullptr));
  EXPECT_NEAR(r.x(), -0.4, 1e-9);
  EXPECT_NEAR(r.y(), 0, 1e-9);
  EXPECT_NEAR(r.z(), 0, 1e-9);
  o.u = uv.x();
  o.u_right = uv.x() - (disparity - 0.1);
  ASSERT_TRUE(ba_residual(o, kCamera, Eigen::Isometry3d::Identity(), X, kSigma, r, nullptr, nullptr));
  EXPECT_NEAR(r.x(), 0, 1e-9);
  EXPECT_NEAR(r.z(), 0.1 / kSigma, 1e-9);
}

TEST(LocalBundleAdjuster, BehindTheCameraIsReportedNotLinearised) {
  BaObservation o;
  Eigen::Vector3d r;
  EXPECT_FALSE(ba_residual(o, kCamera, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -1), kSigma, r, nullptr, nullptr));
}

// Keyframes on an arc looking at a cloud of points 2-4 m ahead; every point seen by every
// keyframe it projects into, with exact measurements; every third observation 2-D only.
struct Scene {
  std::vector<BaKeyFrame> keyframes;
  std::vector<Eigen::Vector3d> points;
  std::vector<BaObservation> observations;
};

Scene make_scene(int keyframe_count, int point_count, int fixed_count) {
  Scene s;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1, 1);
  for (int k = 0; k < keyframe_count; ++k) {
    const double a = 0.06 * k;
    Eigen::Isometry3d T_wc = Eigen::Isometry3d::Identity();
    T_wc.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                    Eigen::AngleAxisd(0.02 * k, Eigen::Vector3d::UnitX()).toRotationMatrix();
    T_wc.translation() = Eigen::Vector3d(0.12 * k, 0.01 * k * k, -0.03 * k);
    BaKeyFrame kf;
    kf.T_cw = T_wc.inverse();
    kf.fixed = k < fixed_count;
    s.keyframes.push_back(kf);
  }
  // Points seen by at least two keyframes: one 2-D observation alone leaves a point's depth free.
  while (s.points.size() < static_cast<size_t>(point_count)) {
    const Eigen::Vector3d X(0.5 + 1.6 * uni(rng), 1.2 * uni(rng), 3 + uni(rng));
    std::vector<size_t> seen_by;
    for (size_t k = 0; k < s.keyframes.size(); ++k) {
      const Eigen::Vector3d c = s.keyframes[k].T_cw * X;
      const Eigen::Vector2d uv = kCamera.project(c);
      if (c.z() > 0.1 && kCamera.in_image(uv.x(), uv.y())) seen_by.push_back(k);
    }
    if (seen_by.size() < 2) continue;
    const int p = static_cast<int>(s.points.size());
    s.points.push_back(X);
    for (size_t k : seen_by) {
      const Eigen::Vector3d c = s.keyframes[k].T_cw * X;
      const Eigen::Vector2d uv = kCamera.project(c);
      BaObservation o;
      o.keyframe = static_cast<int>(k);
      o.point = p;
      o.u = uv.x();
      o.v = uv.y();
      o.u_right = s.observations.size() % 3 == 0 ? -1 : uv.x() - kCamera.bf / c.z();
      o.inv_sigma2 = 1 / std::pow(1.2, 2 * static_cast<int>(s.observations.size() % 4));
      s.observations.push_back(o);
    }
  }
  return s;
}

void perturb(Scene& s, double pose_scale, double point_scale) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 1);
  for (BaKeyFrame& kf : s.keyframes) {
    if (kf.fixed) continue;
    Vector6d xi;
    for (int a = 0; a < 6; ++a) xi[a] = pose_scale * n(rng);
    kf.T_cw = apply_update(kf.T_cw, xi);
  }
  for (Eigen::Vector3d& p : s.points) p += point_scale * Eigen::Vector3d(n(rng), n(rng), n(rng));
}

double rms_residual(const Scene& s, bool inliers_only) {
  double sum = 0;
  int n = 0;
  Eigen::Vector3d r;
  for (const BaObservation& o : s.observations) {
    if (inliers_only && o.outlier) continue;
    EXPECT_TRUE(ba_residual(o, kCamera, s.keyframes[static_cast<size_t>(o.keyframe)].T_cw,
                            s.points[static_cast<size_t>(o.point)], kSigma, r, nullptr, nullptr));
    sum += o.stereo() ? r.squaredNorm() : r.head<2>().squaredNorm();
    n += o.stereo() ? 3 : 2;
  }
  return std::sqrt(sum / n);
}

// Largest rotation (rad) and translation (m) difference of a keyframe from the truth.
std::pair<double, double> pose_error(const Scene& a, const Scene& truth) {
  double rot = 0, trans = 0;
  for (size_t k = 0; k < a.keyframes.size(); ++k) {
    const Eigen::Isometry3d d = a.keyframes[k].T_cw * truth.keyframes[k].T_cw.inverse();
    rot = std::max(rot, Eigen::AngleAxisd(d.linear()).angle());
    trans = std::max(trans, (a.keyframes[k].T_cw.inverse().translation() - truth.keyframes[k].T_cw.inverse().translation()).norm());
  }
  return {rot, trans};
}

TEST(LocalBundleAdjuster, RecoversPerturbedPosesAndPointsWithTwoFixedKeyframes) {
  const Scene truth = make_scene(8, 300, 2);
  ASSERT_GT(truth.observations.size(), 1500u);
  Scene s = truth;
  perturb(s, 0.01, 0.03);
  ASSERT_GT(rms_residual(s, false), 1);
  LocalBundleAdjuster ba;
  const int inliers = ba.optimise(s.keyframes, s.points, s.observations, kCamera);
  EXPECT_EQ(inliers, static_cast<int>(s.observations.size()));
  EXPECT_LT(rms_residual(s, false), 1e-6);
  const auto [rot, trans] = pose_error(s, truth);
  EXPECT_LT(rot, 1e-6);
  EXPECT_LT(trans, 1e-6);
  for (size_t p = 0; p < s.points.size(); ++p) EXPECT_LT((s.points[p] - truth.points[p]).norm(), 1e-6) << p;
  for (size_t k = 0; k < 2; ++k)
    EXPECT_TRUE(s.keyframes[k].T_cw.isApprox(truth.keyframes[k].T_cw, 0)) << "fixed keyframe " << k << " moved";
}

TEST(LocalBundleAdjuster, AllStereoObservationsAndOneFixedKeyframeFixTheGauge) {
  Scene truth = make_scene(8, 300, 1);
  for (BaObservation& o : truth.observations)
    if (!o.stereo()) {
      const Eigen::Vector3d c = truth.keyframes[static_cast<size_t>(o.keyframe)].T_cw * truth.points[static_cast<size_t>(o.point)];
      o.u_right = o.u - kCamera.bf / c.z();
    }
  Scene s = truth;
  perturb(s, 0.005, 0.02);
  LocalBundleAdjuster ba;
  ba.optimise(s.keyframes, s.points, s.observations, kCamera);
  EXPECT_LT(rms_residual(s, false), 1e-6);
  const auto [rot, trans] = pose_error(s, truth);
  EXPECT_LT(rot, 1e-6);
  EXPECT_LT(trans, 1e-6);
  EXPECT_TRUE(s.keyframes[0].T_cw.isApprox(truth.keyframes[0].T_cw, 0));
}

TEST(LocalBundleAdjuster, FlagsGrossOutliersAndIsNotBiasedByThem) {
  const Scene truth = make_scene(8, 300, 2);
  Scene s = truth;
  std::vector<size_t> shifted;
  for (size_t i = 5; i < s.observations.size(); i += 97) {
    s.observations[i].u += 50;
    if (s.observations[i].stereo()) s.observations[i].u_right += 50;
    shifted.push_back(i);
  }
  ASSERT_GE(shifted.size(), 15u);
  perturb(s, 0.005, 0.02);
  LocalBundleAdjuster ba;
  const int inliers = ba.optimise(s.keyframes, s.points, s.observations, kCamera);
  EXPECT_EQ(inliers, static_cast<int>(s.observations.size() - shifted.size()));
  for (size_t i : shifted) EXPECT_TRUE(s.observations[i].outlier) << "observation " << i;
  EXPECT_LT(rms_residual(s, true), 1e-6);
  const auto [rot, trans] = pose_error(s, truth);
  EXPECT_LT(rot, 1e-6);
  EXPECT_LT(trans, 1e-6);
}

TEST(LocalBundleAdjuster, ZeroIterationsOnlyGates) {
  const Scene truth = make_scene(4, 50, 1);
  Scene s = truth;
  s.observations[3].u += 50;
  LocalBundleAdjuster ba;
  LocalBaSettings settings;
  settings.iterations = 0;
  EXPECT_EQ(ba.optimise(s.keyframes, s.points, s.observations, kCamera, settings),
            static_cast<int>(s.observations.size()) - 1);
  EXPECT_TRUE(s.observations[3].outlier);
  for (size_t k = 0; k < s.keyframes.size(); ++k) EXPECT_TRUE(s.keyframes[k].T_cw.isApprox(truth.keyframes[k].T_cw, 0));
}

// The scene as a map: keyframe k's observations in order, at octave (index mod 4).
Map as_map(const Scene& s) {
  Map map;
  for (const Eigen::Vector3d& X : s.points) {
    MapPoint p;
    p.position = X;
    p.normal = Eigen::Vector3d::UnitZ();
    map.points.push_back(p);
  }
  for (size_t k = 0; k < s.keyframes.size(); ++k) {
    KeyFrame kf;
    kf.id = static_cast<int>(k);
    kf.T_cw = s.keyframes[k].T_cw;
    map.keyframes.push_back(kf);
  }
  for (size_t i = 0; i < s.observations.size(); ++i) {
    const BaObservation& o = s.observations[i];
    KeyFrame& kf = map.keyframes[static_cast<size_t>(o.keyframe)];
    kf.points.push_back(o.point);
    kf.observations.push_back({static_cast<float>(o.u), static_cast<float>(o.v), static_cast<float>(o.u_right),
                               static_cast<int>(i % 4)});
    ++map.points[static_cast<size_t>(o.point)].observations;
  }
  return map;
}

TEST(LocalMapper, MovesTheCovisibleWindowOnlyAndDropsOutlierObservations) {
  // Keyframes 4-7 and the points perturbed; with a window of 3 the newest keyframe and its
  // three most covisible neighbours (4, 5, 6 on the arc) move back, 0-3 stay put.
  const Scene truth = make_scene(8, 300, 4);
  Scene perturbed = truth;
  perturb(perturbed, 0.003, 0.01);
  Map map = as_map(perturbed);
  const Map original = map;
  // One observation of the newest keyframe 50 px off (coordinates rounded to float are exact
  // enough: a few micro-pixels).
  KeyFrame& newest = map.keyframes.back();
  newest.observations[10].u += 50;
  newest.observations[10].u_right += newest.observations[10].u_right >= 0 ? 50 : 0;
  const int outlier_point = newest.points[10];
  const size_t newest_count = newest.points.size();

  LocalMappingSettings settings;
  settings.window = 3;
  LocalMapper mapper(settings, kCamera, ScaleLevels(8, 1.2));
  EXPECT_EQ(mapper.adjust(map, 7), 1);

  for (size_t k = 0; k < 4; ++k)
    EXPECT_TRUE(map.keyframes[k].T_cw.isApprox(original.keyframes[k].T_cw, 0)) << "keyframe " << k << " moved";
  for (size_t k = 4; k < 8; ++k) {
    const Eigen::Isometry3d d = map.keyframes[k].T_cw * truth.keyframes[k].T_cw.inverse();
    EXPECT_LT(Eigen::AngleAxisd(d.linear()).angle(), 1e-5) << "keyframe " << k;
    EXPECT_LT(d.translation().norm(), 1e-5) << "keyframe " << k;
  }
  EXPECT_EQ(map.keyframes.back().points.size(), newest_count - 1);
  EXPECT_EQ(map.keyframes.back().observations.size(), newest_count - 1);
  EXPECT_EQ(std::count(map.keyframes.back().points.begin(), map.keyframes.back().points.end(), outlier_point), 0);
  EXPECT_EQ(map.points[static_cast<size_t>(outlier_point)].observations,
            original.points[static_cast<size_t>(outlier_point)].observations - 1);
}

TEST(LocalMapper, AnObservationRewrittenSinceGatherIsLeftAsItIs) {
  // As the mapping thread sees it: between gather() and write_back() point fusion compacted
  // the newest keyframe's points (its first observation removed, so every slot moved up by
  // one). The outlier found by the solve is no longer where gather() saw it: nothing of the
  // rewritten keyframe is removed, and no other observation in its place.
  const Scene truth = make_scene(8, 300, 4);
  Scene perturbed = truth;
  perturb(perturbed, 0.003, 0.01);
  Map map = as_map(perturbed);
  KeyFrame& newest = map.keyframes.back();
  newest.observations[10].u += 50;
  newest.observations[10].u_right += newest.observations[10].u_right >= 0 ? 50 : 0;
  const int outlier_point = newest.points[10];
  LocalMappingSettings settings;
  settings.window = 3;
  LocalMapper mapper(settings, kCamera, ScaleLevels(8, 1.2));
  ASSERT_TRUE(mapper.gather(map, 7));
  mapper.solve();
  newest.points.erase(newest.points.begin());
  newest.observations.erase(newest.observations.begin());
  const std::vector<int> rewritten = newest.points;
  const int observations = map.points[static_cast<size_t>(outlier_point)].observations;
  EXPECT_EQ(mapper.write_back(map), 0);
  EXPECT_EQ(map.keyframes.back().points, rewritten);
  EXPECT_EQ(map.points[static_cast<size_t>(outlier_point)].observations, observations);
}

TEST(LocalMapper, TheWindowsOldestKeyframeHoldsTheGaugeWhenNothingElseDoes) {
  // Keyframe 0 sees none of the others' points (as after a re-anchor): keyframes 1 and 2 are
  // all there is, 1 holds still and 2 moves back.
  const Scene truth = make_scene(3, 200, 2);
  Scene perturbed = truth;
  perturb(perturbed, 0.003, 0.0);
  Map map = as_map(perturbed);
  for (int id : map.keyframes[0].points) --map.points[static_cast<size_t>(id)].observations;
  map.keyframes[0].points.clear();
  map.keyframes[0].observations.clear();
  LocalMapper mapper(LocalMappingSettings{}, kCamera, ScaleLevels(8, 1.2));
  mapper.adjust(map, 2);
  EXPECT_TRUE(map.keyframes[1].T_cw.isApprox(truth.keyframes[1].T_cw, 0));
  const Eigen::Isometry3d d = map.keyframes[2].T_cw * truth.keyframes[2].T_cw.inverse();
  EXPECT_LT(Eigen::AngleAxisd(d.linear()).angle(), 1e-5);
  EXPECT_LT(d.translation().norm(), 1e-5);
}

TEST(LocalMapper, ZeroIterationsLeaveTheMapAlone) {
  Scene s = make_scene(4, 60, 1);
  perturb(s, 0.003, 0.01);
  Map map = as_map(s);
  LocalMappingSettings settings;
  settings.iterations = 0;
  LocalMapper mapper(settings, kCamera, ScaleLevels(8, 1.2));
  EXPECT_EQ(mapper.adjust(map, 3), 0);
  for (size_t k = 0; k < 4; ++k) EXPECT_TRUE(map.keyframes[k].T_cw.isApprox(s.keyframes[k].T_cw, 0));
  for (size_t p = 0; p < s.points.size(); ++p) EXPECT_EQ(map.points[p].position, s.points[p]);
}

}  // namespace
}  // namespace slamperf::sparse_orb
