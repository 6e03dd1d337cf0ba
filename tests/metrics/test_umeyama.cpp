// Umeyama recovers a known Sim(3) / SE(3) from synthetic trajectories; degenerate input fails.
#include <gtest/gtest.h>

#include <random>

#include "runner/common/error.h"
#include "runner/metrics/alignment.h"
#include "runner/metrics/umeyama.h"
#include "tests/metrics/metrics_test_data.h"

namespace slamperf::metrics {
namespace {

Poses random_walk(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> step(0.0, 0.3);
  Poses poses;
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < n; ++i) {
    p.translation() += Eigen::Vector3d(step(rng), step(rng), step(rng));
    p.linear() = p.linear() * Eigen::AngleAxisd(step(rng), Eigen::Vector3d(1, 2, 3).normalized());
    poses.push_back(p);
  }
  return poses;
}

struct KnownSim3 {
  Eigen::Matrix3d r = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.2, -0.5, 0.8).normalized()).toRotationMatrix();
  Eigen::Vector3d t{3.0, -1.5, 0.25};
  double c = 2.5;
};

// est = S⁻¹ applied to ref, so aligning est must give back S (ref = c R est + t).
Poses transformed_by_inverse(const Poses& ref, const KnownSim3& s) {
  Poses est;
  for (const auto& q : ref) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = s.r.transpose() * q.linear();
    p.translation() = s.r.transpose() * (q.translation() - s.t) / s.c;
    est.push_back(p);
  }
  return est;
}

TEST(Umeyama, RecoversSim3) {
  const Poses ref = random_walk(200, 7);
  const KnownSim3 s;
  Poses est = transformed_by_inverse(ref, s);
  const AlignmentResult a = align_estimate(ref, est, Align::Sim3);
  EXPECT_NEAR(a.scale, s.c, 1e-12);
  EXPECT_TRUE((a.matrix.topLeftCorner<3, 3>().isApprox(s.c * s.r, 1e-12)));
  EXPECT_TRUE((a.matrix.topRightCorner<3, 1>().isApprox(s.t, 1e-12)));
  for (std::size_t i = 0; i < ref.size(); ++i) {
    EXPECT_LT((est[i].translation() - ref[i].translation()).norm(), 1e-10);
    EXPECT_TRUE(est[i].linear().isApprox(ref[i].linear(), 1e-12));
  }
}

TEST(Umeyama, Se3KeepsScaleOneAndRecoversRigidMotion) {
  const Poses ref = random_walk(100, 3);
  KnownSim3 s;
  s.c = 1.0;
  Poses est = transformed_by_inverse(ref, s);
  const AlignmentResult a = align_estimate(ref, est, Align::SE3);
  EXPECT_EQ(a.scale, 1.0);
  EXPECT_TRUE((a.matrix.topLeftCorner<3, 3>().isApprox(s.r, 1e-12)));
  EXPECT_TRUE((a.matrix.topRightCorner<3, 1>().isApprox(s.t, 1e-12)));
}

TEST(Umeyama, ScaleOnlyRescalesPositions) {
  const Poses ref = random_walk(100, 5);
  Poses est = ref;
  for (auto& p : est) p.translation() /= 4.0;
  const AlignmentResult a = align_estimate(ref, est, Align::Scale);
  EXPECT_NEAR(a.scale, 4.0, 1e-12);
  for (std::size_t i = 0; i < ref.size(); ++i)
    EXPECT_LT((est[i].translation() - ref[i].translation()).norm(), 1e-10);
}

TEST(Umeyama, OriginAlignmentMapsFirstPoseOntoReference) {
  const Poses ref = random_walk(50, 9);
  Poses est = random_walk(50, 10);
  align_estimate(ref, est, Align::Origin);
  EXPECT_TRUE(est[0].matrix().isApprox(ref[0].matrix(), 1e-12));
}

TEST(Umeyama, ReflectionIsNotAllowed) {
  // A mirrored copy: the best rotation (det +1) cannot fit it exactly.
  const Poses ref = random_walk(100, 11);
  Eigen::Matrix3Xd x(3, 100), y(3, 100);
  for (int i = 0; i < 100; ++i) {
    y.col(i) = ref[static_cast<std::size_t>(i)].translation();
    x.col(i) = y.col(i).cwiseProduct(Eigen::Vector3d(1, 1, -1));
  }
  const Similarity s = umeyama_alignment(x, y, false);
  EXPECT_NEAR(s.rotation.determinant(), 1.0, 1e-12);
}

TEST(Umeyama, CollinearPointsAreDegenerate) {
  Eigen::Matrix3Xd x(3, 10);
  for (int i = 0; i < 10; ++i) x.col(i) = Eigen::Vector3d(i, 2.0 * i, -i);
  try {
    umeyama_alignment(x, x, true);
    FAIL() << "no error for collinear points";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("degenerate alignment"), std::string::npos) << e.what();
  }
  Eigen::Matrix3Xd one(3, 1);
  one.col(0) = Eigen::Vector3d(1, 2, 3);
  EXPECT_THROW(umeyama_alignment(one, one, false), UserError);
}

TEST(Umeyama, PlanarPointsAreEnough) {
  // Rank 2 is accepted (evo: at least m - 1 singular values above eps).
  Eigen::Matrix3Xd x(3, 4);
  x << 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0;
  EXPECT_NO_THROW(umeyama_alignment(x, x, false));
}

}  // namespace
}  // namespace slamperf::metrics
