// evaluate(): ground truth that ends early or has gaps, monocular Sim(3), errors, JSON shape.
#include <gtest/gtest.h>

#include "runner/common/error.h"
#include "runner/metrics/evaluate.h"
#include "tests/metrics/metrics_test_data.h"
#include "tests/metrics/reference_metrics.h"

namespace slamperf::metrics {
namespace {

using test::make_trajectory;
using test::pose;

Eigen::Isometry3d wiggle(std::size_t i) {
  const double t = static_cast<double>(i) * 0.1;
  return pose(std::cos(t), std::sin(t), 0.1 * t, t);
}

TEST(Evaluate, GroundTruthEndingEarlyAndWithGapsIsCountedNotFatal) {
  // Estimate: 150 poses at 10 Hz. GT: the first 100 only, without poses 40..59.
  const Trajectory est = make_trajectory(150, 100'000'000, wiggle);
  Trajectory gt;
  for (std::size_t i = 0; i < 100; ++i)
    if (i < 40 || i >= 60) gt.push_back(est.stamps_ns[i], wiggle(i));
  const EvalResult r = evaluate(gt, est, EvalOptions{});
  EXPECT_EQ(r.n, 80u);
  EXPECT_EQ(r.est_skipped_before_ref, 0u);
  EXPECT_EQ(r.est_skipped_after_ref, 50u);
  EXPECT_EQ(r.est_skipped_in_gaps, 20u);
  EXPECT_LT(r.ape.max, 1e-12);
}

TEST(Evaluate, EstimateStartingBeforeGroundTruth) {
  const Trajectory est = make_trajectory(50, 100'000'000, wiggle);
  Trajectory gt;
  for (std::size_t i = 10; i < 50; ++i) gt.push_back(est.stamps_ns[i], wiggle(i));
  const EvalResult r = evaluate(gt, est, EvalOptions{});
  EXPECT_EQ(r.n, 40u);
  EXPECT_EQ(r.est_skipped_before_ref, 10u);
}

TEST(Evaluate, NoOverlapIsOneClearError) {
  const Trajectory gt = make_trajectory(20, 100'000'000, wiggle);
  const Trajectory est = make_trajectory(20, 100'000'000, wiggle, 5'000'000'000);
  try {
    evaluate(gt, est, EvalOptions{});
    FAIL();
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "no matching timestamps with max diff 0.01 s and offset 0 s");
  }
  EvalOptions shifted;
  shifted.t_offset = -5;
  EXPECT_EQ(evaluate(gt, est, shifted).n, 20u);
}

TEST(Evaluate, EmptyTrajectoriesAreErrors) {
  const Trajectory some = make_trajectory(5, 100'000'000, wiggle);
  EXPECT_THROW(evaluate(Trajectory{}, some, EvalOptions{}), UserError);
  EXPECT_THROW(evaluate(some, Trajectory{}, EvalOptions{}), UserError);
}

TEST(Evaluate, CollinearTrajectoryIsDegenerateUnlessNotAligned) {
  const Trajectory line = make_trajectory(30, 100'000'000, [](std::size_t i) {
    return pose(0.1 * static_cast<double>(i), 0, 0);
  });
  EXPECT_THROW(evaluate(line, line, EvalOptions{}), UserError);
  EvalOptions none;
  none.align = Align::None;
  EXPECT_EQ(evaluate(line, line, none).ape.max, 0.0);
}

TEST(Evaluate, MonocularKeyframesNeedSim3) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_trajectories");
  const Trajectory gt = read_trajectory(test::tum_file("freiburg1_xyz-groundtruth.txt"));
  const Trajectory mono = read_trajectory(test::tum_file("freiburg1_xyz-ORB_kf_mono.txt"));
  ASSERT_EQ(mono.size(), 32u);
  EvalOptions sim3, se3;
  sim3.align = Align::Sim3;
  const EvalResult r = evaluate(gt, mono, sim3);
  const EvalResult rigid = evaluate(gt, mono, se3);
  EXPECT_EQ(r.n, 32u);
  EXPECT_LT(r.ape.rmse, 0.5 * rigid.ape.rmse);
  // The same numbers from the brute-force reference.
  const auto pairs = reference::evo_associate(stamps_seconds(gt), stamps_seconds(mono), 0.01, 0);
  reference::Matrices q, p;
  for (auto [i, j] : pairs) q.push_back(gt.poses[i].matrix()), p.push_back(mono.poses[j].matrix());
  const auto [t, c] = reference::umeyama(p, q, true);
  const auto ref_ape = reference::stats(reference::ape(q, reference::apply_sim3(p, t, c)));
  EXPECT_NEAR(r.alignment.scale, c, 1e-12 * c);
  EXPECT_NEAR(r.ape.rmse, ref_ape.rmse, 1e-12);
  // Sim(3) APE is invariant to a similarity applied to the estimate.
  Trajectory moved = mono;
  Eigen::Isometry3d g = pose(5, -2, 1, 0.7);
  for (auto& p_i : moved.poses) {
    p_i.translation() *= 3.0;
    p_i = g * p_i;
  }
  const EvalResult again = evaluate(gt, moved, sim3);
  EXPECT_NEAR(again.ape.rmse, r.ape.rmse, 1e-10);
  EXPECT_NEAR(again.alignment.scale, r.alignment.scale / 3.0, 1e-10);
}

TEST(Evaluate, RpeWithTooFewPosesIsAnError) {
  const Trajectory t = make_trajectory(3, 100'000'000, wiggle);
  EvalOptions o;
  o.align = Align::None;
  o.rpe_delta = 5;
  EXPECT_THROW(evaluate(t, t, o), UserError);
}

TEST(Evaluate, JsonShape) {
  const Trajectory t = make_trajectory(30, 100'000'000, wiggle);
  const nlohmann::json j = to_json(evaluate(t, t, EvalOptions{}));
  EXPECT_EQ(j["n"], 30);
  EXPECT_EQ(j["alignment"]["type"], "se3");
  EXPECT_EQ(j["alignment"]["scale"], 1.0);
  EXPECT_EQ(j["alignment"]["matrix"].size(), 16u);
  for (const char* block : {"ape"})
    for (const char* key : {"rmse", "mean", "median", "std", "min", "max"}) EXPECT_TRUE(j[block].contains(key));
  EXPECT_EQ(j["rpe"]["n"], 29);
  EXPECT_TRUE(j["rpe"]["trans"].contains("rmse"));
  EXPECT_TRUE(j["rpe"]["rot_deg"].contains("max"));
  EXPECT_FALSE(j.contains("kitti"));
  EXPECT_TRUE(j.contains("slambench_mean_ate"));
  EXPECT_EQ(j["est_skipped"]["after_ref"], 0);
}

TEST(Evaluate, OptionValidation) {
  const Trajectory t = make_trajectory(30, 100'000'000, wiggle);
  EvalOptions o;
  o.rpe_delta = 1.5;
  EXPECT_THROW(evaluate(t, t, o), UsageError);
  o = EvalOptions{};
  o.t_max_diff = -1;
  EXPECT_THROW(evaluate(t, t, o), UsageError);
  EXPECT_THROW(parse_align("sim2"), UsageError);
  EXPECT_EQ(parse_align("sim3"), Align::Sim3);
  EXPECT_EQ(parse_rpe_unit("m"), RpeUnit::Metres);
}

}  // namespace
}  // namespace slamperf::metrics
