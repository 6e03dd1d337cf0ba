// Motion-only BA: the residual's Jacobian against central finite differences of the update it
// is taken for, and pose recovery from a perturbed start with gross outliers gated out.
#include "pose_optimizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace slamperf::sparse_orb {
namespace {

const Camera kCamera(640, 480, 525, 525, 319.5, 239.5, 0.08);

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, -0.4).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  return T;
}

void check_jacobian(bool stereo) {
  const Eigen::Isometry3d T = some_pose();
  PoseObservation o;
  o.point_world = T.inverse() * Eigen::Vector3d(0.4, -0.3, 2.1);
  o.u = 400;
  o.v = 200;
  o.u_right = stereo ? 380 : -1;
  Eigen::Vector3d r;
  Eigen::Matrix<double, 3, 6> J;
  ASSERT_TRUE(pose_residual(o, kCamera, T, r, &J));
  const double h = 1e-6;
  for (int k = 0; k < 6; ++k) {
    Vector6d xi = Vector6d::Zero();
    xi[k] = h;
    Eigen::Vector3d rp, rm;
    ASSERT_TRUE(pose_residual(o, kCamera, apply_update(T, xi), rp, nullptr));
    ASSERT_TRUE(pose_residual(o, kCamera, apply_update(T, -xi), rm, nullptr));
    const Eigen::Vector3d numeric = (rp - rm) / (2 * h);
    for (int row = 0; row < 3; ++row) EXPECT_NEAR(J(row, k), numeric[row], 1e-4 * (1 + std::abs(numeric[row])))
        << "row " << row << " column " << k << (stereo ? " stereo" : " mono");
  }
  if (!stereo) {
    EXPECT_EQ(J.row(2).norm(), 0);
  }
}

TEST(PoseOptimizer, JacobianMatchesFiniteDifferencesForMonoObservations) { check_jacobian(false); }

TEST(PoseOptimizer, JacobianMatchesFiniteDifferencesForStereoObservations) { check_jacobian(true); }

TEST(PoseOptimizer, UpdatesKeepTheRotationOrthonormalThroughTheConstantVelocityChain) {
  // Tracking predicts T_k+1 = T_k T_k-1^-1 T_k and refines it; Isometry3d inverts by
  // transposing, so rounding drift off a rotation must not survive an update.
  Eigen::Isometry3d previous = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d current = apply_update(previous, (Vector6d() << 0.03, -0.01, 0.02, 0.04, -0.07, 0.02).finished());
  Vector6d refinement;
  refinement << 1e-4, -2e-4, 1e-4, 3e-5, 2e-5, -1e-5;
  for (int k = 0; k < 80; ++k) {
    const Eigen::Isometry3d predicted = current * previous.inverse() * current;
    previous = current;
    current = apply_update(predicted, refinement);
    const Eigen::Matrix3d R = current.linear();
    ASSERT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12) << "frame " << k;
  }
}

TEST(PoseOptimizer, RecoversThePoseAndRejectsGrossOutliers) {
  const Eigen::Isometry3d truth = some_pose();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-1.5, 1.5), uz(1, 4), unit(0, 1);
  std::normal_distribution<double> pixel(0, 0.5);
  std::vector<PoseObservation> obs;
  std::vector<bool> corrupted;
  while (obs.size() < 300) {
    const Eigen::Vector3d pc(ux(rng), ux(rng) * 0.75, uz(rng));
    const Eigen::Vector2d uv = kCamera.project(pc);
    if (!kCamera.in_image(uv.x(), uv.y())) continue;
    PoseObservation o;
    o.point_world = truth.inverse() * pc;
    o.u = uv.x() + pixel(rng);
    o.v = uv.y() + pixel(rng);
    o.u_right = obs.size() % 3 ? uv.x() - kCamera.bf / pc.z() + pixel(rng) : -1;  // a third mono
    const bool bad = obs.size() % 5 == 0;  // 20 % matched to the wrong feature
    if (bad) {
      o.u += 40 + 60 * unit(rng);
      o.v -= 30 + 50 * unit(rng);
    }
    obs.push_back(o);
    corrupted.push_back(bad);
  }
  Eigen::Isometry3d T = truth;
  T.translation() += Eigen::Vector3d(0.05, -0.04, 0.06);
  T.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()).toRotationMatrix() * T.linear();
  const int inliers = optimise_pose(obs, kCamera, T);
  EXPECT_NEAR((T.translation() - truth.translation()).norm(), 0, 0.005);
  EXPECT_NEAR(Eigen::AngleAxisd(T.linear() * truth.linear().transpose()).angle(), 0, 0.002);
  int wrong = 0;
  for (size_t i = 0; i < obs.size(); ++i) wrong += obs[i].outlier != corrupted[i] ? 1 : 0;
  EXPECT_EQ(inliers, std::count_if(obs.begin(), obs.end(), [](const PoseObservation& o) { return !o.outlier; }));
  EXPECT_LE(wrong, 6) << "gating disagreed with the corruption for " << wrong << " of 300";
}

}  // namespace
}  // namespace slamperf::sparse_orb
