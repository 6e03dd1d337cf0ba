// RPE pair selection and values on analytic trajectories (evo's definition, docs/eval.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "runner/metrics/pose_errors.h"
#include "tests/metrics/metrics_test_data.h"

namespace slamperf::metrics {
namespace {

using test::pose;

// Straight line along x: reference steps 1 m, estimate steps `step` m.
Poses line(std::size_t n, double step) {
  Poses p;
  for (std::size_t i = 0; i < n; ++i) p.push_back(pose(step * static_cast<double>(i), 0, 0));
  return p;
}

// Body-frame motion of (s, 0, 0) then a yaw of `yaw` per step: a circle (or polygon).
Poses circle(std::size_t n, double s, double yaw) {
  Poses p;
  Eigen::Isometry3d current = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d step = pose(s, 0, 0, yaw);
  for (std::size_t i = 0; i < n; ++i) {
    p.push_back(current);
    current = current * step;
  }
  return p;
}

TEST(RpePairs, FramesConsecutiveAndAllPairs) {
  const Poses p = line(11, 1.0);
  EXPECT_EQ(rpe_pairs(p, 1, RpeUnit::Frames, false).size(), 10u);
  const IndexPairs three = rpe_pairs(p, 3, RpeUnit::Frames, false);
  EXPECT_EQ(three, (IndexPairs{{0, 3}, {3, 6}, {6, 9}}));  // ⌊(n − 1)/Δ⌋ pairs
  const IndexPairs all = rpe_pairs(p, 3, RpeUnit::Frames, true);
  EXPECT_EQ(all.size(), 8u);  // n − Δ
  EXPECT_EQ(all.front(), (std::pair<std::size_t, std::size_t>{0, 3}));
  EXPECT_EQ(all.back(), (std::pair<std::size_t, std::size_t>{7, 10}));
}

TEST(RpePairs, MetresConsecutiveSkipsTheFirstDelta) {
  const Poses p = line(11, 1.1);
  // path: 1.1, 2.2 ≥ 2 → id 2, reset; 1.1, 2.2 → id 4; … ids 2, 4, 6, 8, 10.
  EXPECT_EQ(rpe_pairs(p, 2.0, RpeUnit::Metres, false),
            (IndexPairs{{2, 4}, {4, 6}, {6, 8}, {8, 10}}));
}

TEST(RpePairs, MetresAllPairsWithinTolerance) {
  const Poses p = line(11, 1.0);
  // Δ = 2.05 m: the nearest is always 2 frames ahead (|2 − 2.05| = 0.05 ≤ 0.205).
  const IndexPairs all = rpe_pairs(p, 2.05, RpeUnit::Metres, true);
  ASSERT_EQ(all.size(), 9u);
  for (const auto& [i, j] : all) EXPECT_EQ(j, i + 2);
  // Δ = 2.5 m: 2 and 3 ahead are tied at 0.5 — above the tolerance 0.25: no pair.
  EXPECT_TRUE(rpe_pairs(p, 2.5, RpeUnit::Metres, true).empty());
  // With a looser tolerance the tie goes to the first (lower) index.
  const IndexPairs loose = rpe_pairs(p, 2.5, RpeUnit::Metres, true, 0.5);
  ASSERT_FALSE(loose.empty());
  EXPECT_EQ(loose.front(), (std::pair<std::size_t, std::size_t>{0, 2}));
  // The last i with a pair is the one whose remaining path can still reach Δ within tol.
  const IndexPairs last = rpe_pairs(p, 2.05, RpeUnit::Metres, true);
  EXPECT_EQ(last.back(), (std::pair<std::size_t, std::size_t>{8, 10}));
}

TEST(RpePairs, MetresAllPairsSkipsStandstill) {
  // Repeated positions (the camera stops): ties resolve to the first index, like argmin.
  Poses p;
  for (double x : {0.0, 1.0, 1.0, 1.0, 2.0, 3.0}) p.push_back(pose(x, 0, 0));
  const IndexPairs all = rpe_pairs(p, 1.0, RpeUnit::Metres, true);
  ASSERT_GE(all.size(), 1u);
  EXPECT_EQ(all[0], (std::pair<std::size_t, std::size_t>{0, 1}));
  EXPECT_EQ(all[1], (std::pair<std::size_t, std::size_t>{1, 4}));
}

TEST(RpeErrors, StraightLineScaleDrift) {
  const Poses ref = line(11, 1.0), est = line(11, 1.1);
  const RpeErrors one = rpe_errors(ref, est, rpe_pairs(est, 1, RpeUnit::Frames, false));
  for (double e : one.trans) EXPECT_NEAR(e, 0.1, 1e-12);
  for (double e : one.rot_deg) EXPECT_NEAR(e, 0.0, 1e-12);
  const RpeErrors all = rpe_errors(ref, est, rpe_pairs(est, 2, RpeUnit::Frames, true));
  ASSERT_EQ(all.trans.size(), 9u);
  for (double e : all.trans) EXPECT_NEAR(e, 0.2, 1e-12);
  const RpeErrors metres = rpe_errors(ref, est, rpe_pairs(est, 2.0, RpeUnit::Metres, false));
  ASSERT_EQ(metres.trans.size(), 4u);
  for (double e : metres.trans) EXPECT_NEAR(e, 0.2, 1e-12);
}

TEST(RpeErrors, CircleWithYawDrift) {
  const double s = 0.5, yaw = 0.1, drift = 0.002;  // rad per step
  const Poses ref = circle(40, s, yaw), est = circle(40, s, yaw + drift);
  // Δ = 1: E has angle `drift` and no translation (the step translation precedes the yaw).
  const RpeErrors one = rpe_errors(ref, est, rpe_pairs(est, 1, RpeUnit::Frames, false));
  for (double e : one.trans) EXPECT_NEAR(e, 0.0, 1e-12);
  for (double e : one.rot_deg) EXPECT_NEAR(e, drift * 180 / std::numbers::pi, 1e-9);
  // Δ = 2: angle 2·drift, translation ‖R(yaw+drift)(s,0,0) − R(yaw)(s,0,0)‖ = 2 s sin(drift/2).
  const RpeErrors two = rpe_errors(ref, est, rpe_pairs(est, 2, RpeUnit::Frames, true));
  ASSERT_EQ(two.trans.size(), 38u);
  for (double e : two.trans) EXPECT_NEAR(e, 2 * s * std::sin(drift / 2), 1e-12);
  for (double e : two.rot_deg) EXPECT_NEAR(e, 2 * drift * 180 / std::numbers::pi, 1e-9);
}

TEST(RotationAngle, SmallAndLargeAngles) {
  for (double a : {1e-9, 1e-4, 0.3, 2.0, 3.1}) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(a, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
    EXPECT_NEAR(rotation_angle(r), a, 1e-15 + 1e-12 * a) << a;
  }
}

}  // namespace
}  // namespace slamperf::metrics
