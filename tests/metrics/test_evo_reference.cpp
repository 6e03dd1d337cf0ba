// evo 1.36's numbers for fr1/xyz GT vs the RGBD-SLAM estimate (../shared/data/README.md), and
// the library against the straightforward reference on the same pairs.
#include <gtest/gtest.h>

#include "runner/metrics/evaluate.h"
#include "tests/metrics/metrics_test_data.h"
#include "tests/metrics/reference_metrics.h"

namespace slamperf::metrics {
namespace {

using test::tum_file;

struct Expected {
  double rmse, mean, median, stddev, min, max;
};

// The README gives 9 decimals: agreement within half a unit of the last digit.
void expect_stats(const Statistics& s, const Expected& e, const char* what) {
  constexpr double tol = 5.01e-10;
  EXPECT_NEAR(s.rmse, e.rmse, tol) << what;
  EXPECT_NEAR(s.mean, e.mean, tol) << what;
  EXPECT_NEAR(s.median, e.median, tol) << what;
  EXPECT_NEAR(s.stddev, e.stddev, tol) << what;
  EXPECT_NEAR(s.min, e.min, tol) << what;
  EXPECT_NEAR(s.max, e.max, tol) << what;
}

class EvoReference : public ::testing::Test {
 protected:
  void SetUp() override {
    SLAMPERF_REQUIRE_SHARED_DATA("tum_trajectories");
    ref_ = read_trajectory(tum_file("freiburg1_xyz-groundtruth.txt"));
    est_ = read_trajectory(tum_file("freiburg1_xyz-rgbdslam.txt"));
  }
  EvalResult eval(Align align) {
    EvalOptions o;
    o.align = align;
    return evaluate(ref_, est_, o);
  }
  Trajectory ref_, est_;
};

TEST_F(EvoReference, ApeWithoutAlignment) {
  const EvalResult r = eval(Align::None);
  EXPECT_EQ(r.n, 785u);
  expect_stats(r.ape, {0.020079418, 0.018062518, 0.016517756, 0.008770888, 0.001256102, 0.043289434},
               "APE none");
}

TEST_F(EvoReference, ApeSe3) {
  const EvalResult r = eval(Align::SE3);
  EXPECT_EQ(r.n, 785u);
  EXPECT_EQ(r.alignment.scale, 1.0);
  expect_stats(r.ape, {0.013470089, 0.012024499, 0.011183187, 0.006070809, 0.000955046, 0.034759546},
               "APE se3");
}

TEST_F(EvoReference, ApeSim3WithScale) {
  const EvalResult r = eval(Align::Sim3);
  EXPECT_EQ(r.n, 785u);
  EXPECT_NEAR(r.alignment.scale, 1.008001390, 5.01e-10);
  expect_stats(r.ape, {0.013389385, 0.011986890, 0.011133899, 0.005965744, 0.000732707, 0.034846145},
               "APE sim3");
}

TEST_F(EvoReference, RpeOneFrame) {
  // evo_rpe without alignment; SE(3) alignment cannot change it (the left factor cancels).
  for (Align align : {Align::None, Align::SE3}) {
    const EvalResult r = eval(align);
    EXPECT_EQ(r.rpe.n, 784u);
    expect_stats(r.rpe.trans, {0.005764371, 0.004815609, 0.004138858, 0.003168261, 0.000171061, 0.020865815},
                 "RPE trans");
    expect_stats(r.rpe.rot_deg, {0.353613161, 0.300306581, 0.262139000, 0.186703575, 0.016937144, 1.633296062},
                 "RPE rot");
  }
}

TEST_F(EvoReference, SkippedEstimatePosesAreCounted) {
  const EvalResult r = eval(Align::SE3);
  EXPECT_EQ(r.est_poses, 788u);
  EXPECT_EQ(r.ref_poses, 3000u);
  EXPECT_EQ(r.est_skipped_before_ref + r.est_skipped_after_ref + r.est_skipped_in_gaps, 788u - 785u);
}

// The library and the brute-force reference agree to ~1e-12 on every statistic.
TEST_F(EvoReference, MatchesStraightforwardReference) {
  const auto pairs = reference::evo_associate(stamps_seconds(ref_), stamps_seconds(est_), 0.01, 0);
  ASSERT_EQ(pairs.size(), 785u);
  reference::Matrices q, p;
  for (auto [i, j] : pairs) {
    q.push_back(ref_.poses[i].matrix());
    p.push_back(est_.poses[j].matrix());
  }
  const auto [t, c] = reference::umeyama(p, q, true);
  const auto aligned = reference::apply_sim3(p, t, c);
  const auto ape = reference::stats(reference::ape(q, aligned));
  const auto [trans, rot] = reference::rpe_frames(q, aligned, 1);
  const auto rpe_t = reference::stats(trans), rpe_r = reference::stats(rot);

  const EvalResult r = eval(Align::Sim3);
  EXPECT_NEAR(r.alignment.scale, c, 1e-12);
  EXPECT_TRUE(r.alignment.matrix.isApprox(t, 1e-12));
  EXPECT_NEAR(r.ape.rmse, ape.rmse, 1e-12);
  EXPECT_NEAR(r.ape.median, ape.median, 1e-12);
  EXPECT_NEAR(r.rpe.trans.rmse, rpe_t.rmse, 1e-12);
  EXPECT_NEAR(r.rpe.trans.max, rpe_t.max, 1e-12);
  EXPECT_NEAR(r.rpe.rot_deg.rmse, rpe_r.rmse, 1e-9);
  EXPECT_NEAR(r.rpe.rot_deg.min, rpe_r.min, 1e-9);
}

// SLAMBench's MeanATE is the mean APE after first-pose (origin) alignment.
TEST_F(EvoReference, SlambenchMeanAteIsOriginAlignedMean) {
  const EvalResult origin = eval(Align::Origin);
  EXPECT_NEAR(origin.slambench_mean_ate, origin.ape.mean, 1e-12);
  EXPECT_NEAR(eval(Align::SE3).slambench_mean_ate, origin.ape.mean, 1e-12);
  EXPECT_GT(origin.ape.mean, eval(Align::SE3).ape.mean);  // first-pose alignment is worse
}

}  // namespace
}  // namespace slamperf::metrics
