// KITTI devkit segment errors: analytic straight-line drift, and the kitti_odom_poses 09/10
// example estimates against the literal devkit re-implementation in reference_metrics.h.
#include <gtest/gtest.h>

#include "runner/metrics/evaluate.h"
#include "runner/metrics/kitti_segments.h"
#include "tests/metrics/metrics_test_data.h"
#include "tests/metrics/reference_metrics.h"

namespace slamperf::metrics {
namespace {

using test::pose;

TEST(KittiSegments, StraightLineWithOnePercentScaleDrift) {
  // 1001 poses 1 m apart (z forward as KITTI); the estimate moves 1.01 m per frame.
  Poses gt, est;
  for (int i = 0; i <= 1000; ++i) {
    gt.push_back(pose(0, 0, i));
    est.push_back(pose(0, 0, 1.01 * i));
  }
  const auto segments = kitti_segment_errors(gt, est);
  // last = first + len + 1 (strictly longer than len), so t_err = 0.01 (len + 1) / len.
  std::size_t expected_count = 0;
  double t_sum = 0;
  for (int len = 100; len <= 800; len += 100)
    for (int first = 0; first + len + 1 <= 1000; first += 10) {
      ++expected_count;
      t_sum += 0.01 * (len + 1) / len;
    }
  ASSERT_EQ(segments.size(), expected_count);
  for (const auto& s : segments) {
    EXPECT_NEAR(s.t_err, 0.01 * (s.length + 1) / s.length, 1e-6);
    EXPECT_EQ(s.r_err, 0.0f);
  }
  const KittiSummary summary = kitti_summary(segments);
  EXPECT_NEAR(summary.t_rel_percent, 100 * t_sum / static_cast<double>(expected_count), 1e-4);
  EXPECT_EQ(summary.r_rel_deg_per_100m, 0.0);
}

TEST(KittiSegments, ConstantYawDriftGivesRotationError) {
  // Straight GT; the estimate turns 1e-4 rad per frame around y: r_err = (last−first)·1e-4 / len.
  Poses gt, est;
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  step.translation() = Eigen::Vector3d(0, 0, 1);
  step.linear() = Eigen::AngleAxisd(1e-4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (int i = 0; i <= 300; ++i) {
    gt.push_back(pose(0, 0, i));
    est.push_back(p);
    p = p * step;
  }
  for (const auto& s : kitti_segment_errors(gt, est))
    EXPECT_NEAR(s.r_err, (s.length + 1) * 1e-4 / s.length, 2e-7);
}

class KittiExamples : public ::testing::TestWithParam<std::tuple<int, const char*>> {};

TEST_P(KittiExamples, MatchesLiteralDevkit) {
  SLAMPERF_REQUIRE_SHARED_DATA("kitti_odom_poses");
  const auto [example, seq] = GetParam();
  const Trajectory gt = read_trajectory(test::kitti_gt(seq));
  const Trajectory est = read_trajectory(test::kitti_result(example, seq));
  EvalOptions options;
  options.align = Align::None;
  options.kitti_segments = true;
  const EvalResult r = evaluate(gt, est, options);
  // Reference on the index-matched poses (example_0 is 13-column and starts at frame 2 or 4).
  reference::Matrices q, p;
  for (std::size_t j = 0; j < est.size(); ++j) {
    q.push_back(gt.poses[static_cast<std::size_t>(est.stamps_ns[j])].matrix());
    p.push_back(est.poses[j].matrix());
  }
  ASSERT_EQ(r.n, q.size());
  const auto segments = reference::kitti_devkit(q, p);
  const auto [t_rel, r_rel] = reference::kitti_stats(segments);
  ASSERT_TRUE(r.kitti.has_value());
  EXPECT_EQ(r.kitti->segments, segments.size());
  EXPECT_NEAR(r.kitti->t_rel_percent, t_rel, 1e-6 * t_rel);
  EXPECT_NEAR(r.kitti->r_rel_deg_per_100m, r_rel, 1e-6 * r_rel);
  EXPECT_GT(t_rel, 0.1);  // real estimates drift: a non-trivial value is being compared
  // SE(3) alignment leaves segment errors unchanged up to rounding; r_rel, an acos of float32
  // values near 1 (devkit), amplifies last-bit changes of the poses to ~1e-4 relative.
  options.align = Align::SE3;
  const EvalResult aligned = evaluate(gt, est, options);
  EXPECT_NEAR(aligned.kitti->t_rel_percent, t_rel, 1e-5 * t_rel);
  EXPECT_NEAR(aligned.kitti->r_rel_deg_per_100m, r_rel, 1e-3 * r_rel);
}

INSTANTIATE_TEST_SUITE_P(Examples, KittiExamples,
                         ::testing::Combine(::testing::Values(0, 1), ::testing::Values("09", "10")));

}  // namespace
}  // namespace slamperf::metrics
