// Association semantics: evo's nearest/inclusive/many-to-one and
// TUM's greedy one-to-one, on synthetic stamps and on the real fr1/xyz files.
#include <gtest/gtest.h>

#include "runner/common/error.h"
#include "runner/metrics/association.h"
#include "tests/metrics/metrics_test_data.h"
#include "tests/metrics/reference_metrics.h"

namespace slamperf::metrics {
namespace {

Trajectory stamps(std::initializer_list<int64_t> ms) {
  Trajectory t;
  for (int64_t v : ms) t.push_back(v * 1'000'000, Eigen::Isometry3d::Identity());
  return t;
}

using Indices = std::vector<std::size_t>;

TEST(AssociateEvo, ShorterTrajectoryDrivesManyToOne) {
  // ref is shorter: each ref pose takes its nearest estimate pose.
  const Trajectory ref = stamps({100, 200});
  const Trajectory est = stamps({0, 95, 104, 150, 199, 300});
  const Association a = associate_evo(ref, est, 0.01, 0);
  EXPECT_EQ(a.ref_index, (Indices{0, 1}));
  EXPECT_EQ(a.est_index, (Indices{2, 4}));  // 104 is 4 ms away, 95 is 5 ms
}

TEST(AssociateEvo, EstimateDrivesOnEqualCountsAndManyToOneIsAllowed) {
  const Trajectory ref = stamps({100, 500, 900});
  const Trajectory est = stamps({98, 102, 900});
  const Association a = associate_evo(ref, est, 0.01, 0);
  EXPECT_EQ(a.est_index, (Indices{0, 1, 2}));
  EXPECT_EQ(a.ref_index, (Indices{0, 0, 2}));  // ref 100 used twice
}

TEST(AssociateEvo, MaxDiffIsInclusiveAndTiesGoToTheLowerIndex) {
  // Binary fractions, so the differences are exact: 0.125 from both neighbours.
  const Trajectory ref = stamps({0, 250, 500, 750});
  const Trajectory est = stamps({125, 625});
  const Association a = associate_evo(ref, est, 0.125, 0);
  EXPECT_EQ(a.ref_index, (Indices{0, 2}));  // argmin keeps the first of equal distances
  EXPECT_EQ(a.est_index, (Indices{0, 1}));
  EXPECT_EQ(associate_evo(ref, est, 0.124, 0).size(), 0u);
}

TEST(AssociateEvo, OffsetIsAddedToTheEstimate) {
  const Trajectory ref = stamps({1000, 2000, 3000});
  const Trajectory est = stamps({500, 1500});
  EXPECT_EQ(associate_evo(ref, est, 0.01, 0).size(), 0u);
  const Association a = associate_evo(ref, est, 0.01, 0.5);
  EXPECT_EQ(a.ref_index, (Indices{0, 1}));
  EXPECT_EQ(a.est_index, (Indices{0, 1}));
}

TEST(AssociateEvo, UnsortedStampsGiveTheSameAsBruteForce) {
  const Trajectory ref = stamps({300, 100, 200, 100, 400, 250});
  const Trajectory est = stamps({101, 199, 305});
  const Association a = associate_evo(ref, est, 0.01, 0);
  const auto expected = reference::evo_associate(stamps_seconds(ref), stamps_seconds(est), 0.01, 0);
  ASSERT_EQ(a.size(), expected.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a.ref_index[k], expected[k].first);
    EXPECT_EQ(a.est_index[k], expected[k].second);
  }
}

TEST(AssociateEvo, FrameIndicesMatchExactly) {
  Trajectory ref, est;
  ref.stamp_kind = est.stamp_kind = StampKind::FrameIndex;
  for (int64_t i : {0, 1, 2, 3, 4}) ref.push_back(i, Eigen::Isometry3d::Identity());
  for (int64_t i : {2, 3, 7}) est.push_back(i, Eigen::Isometry3d::Identity());
  const Association a = associate_evo(ref, est, 0.01, 0);
  EXPECT_EQ(a.ref_index, (Indices{2, 3}));
  EXPECT_EQ(a.est_index, (Indices{0, 1}));
}

TEST(AssociateEvo, MixingFrameIndicesAndTimesIsAnError) {
  Trajectory ref = stamps({0, 1});
  Trajectory est = stamps({0, 1});
  est.stamp_kind = StampKind::FrameIndex;
  EXPECT_THROW(associate_evo(ref, est, 0.01, 0), UserError);
}

TEST(AssociateTum, GreedyOneToOneStrictInequality) {
  const Trajectory ref = stamps({1000, 5000, 9000, 13000});
  const Trajectory est = stamps({875, 1125, 9000, 9125, 13250});
  const Association a = associate_tum(ref, est, 0.25, 0);
  // 875 and 1125 are both 0.125 s from 1000: the tie goes to the smaller b; 13250 is exactly
  // 0.25 s away: rejected (strict); 9125 loses to the exact 9000.
  EXPECT_EQ(a.ref_index, (Indices{0, 2}));
  EXPECT_EQ(a.est_index, (Indices{0, 2}));
}

TEST(AssociateTum, GlobalGreedyOrderNotPerPose) {
  // ref 100's nearest is 106 (6 ms) but 106 is taken by ref 105 (1 ms) first.
  const Trajectory ref = stamps({100, 105});
  const Trajectory est = stamps({92, 106});
  const Association a = associate_tum(ref, est, 0.01, 0);
  EXPECT_EQ(a.ref_index, (Indices{0, 1}));
  EXPECT_EQ(a.est_index, (Indices{0, 1}));
}

// Real data: evo's count (785, README) against the brute-force reference pair by pair, and
// the TUM rule's count at its own default.
TEST(AssociateRealData, Fr1XyzPairSets) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_trajectories");
  const Trajectory ref = read_trajectory(test::tum_file("freiburg1_xyz-groundtruth.txt"));
  const Trajectory est = read_trajectory(test::tum_file("freiburg1_xyz-rgbdslam.txt"));
  for (double max_diff : {0.01, 0.02, 0.005}) {
    const Association a = associate_evo(ref, est, max_diff, 0);
    const auto expected = reference::evo_associate(stamps_seconds(ref), stamps_seconds(est), max_diff, 0);
    ASSERT_EQ(a.size(), expected.size()) << max_diff;
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a.ref_index[k], expected[k].first) << max_diff << " pair " << k;
      ASSERT_EQ(a.est_index[k], expected[k].second) << max_diff << " pair " << k;
    }
  }
  EXPECT_EQ(associate_evo(ref, est, 0.01, 0).size(), 785u);
  // One-to-one can only lose pairs against many-to-one, and all TUM pairs are < max_diff.
  const Association tum = associate_tum(ref, est, 0.02, 0);
  EXPECT_LE(tum.size(), associate_evo(ref, est, 0.02, 0).size());
  EXPECT_GE(tum.size(), 780u);
  const auto tr = stamps_seconds(ref), te = stamps_seconds(est);
  for (std::size_t k = 0; k < tum.size(); ++k)
    EXPECT_LT(std::fabs(tr[tum.ref_index[k]] - te[tum.est_index[k]]), 0.02);
}

}  // namespace
}  // namespace slamperf::metrics
