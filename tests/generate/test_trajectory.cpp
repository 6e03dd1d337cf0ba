// Trajectories: analytic derivatives against finite differences, rest at both ends, and
// IMU readings that integrate back to the trajectory.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "runner/common/error.h"
#include "runner/generate/sensor_models.h"
#include "runner/generate/trajectory.h"

using namespace slamperf::generate;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

Vector3d log_so3(const Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

TEST(GenerateTrajectory, AnalyticDerivativesMatchFiniteDifferences) {
  for (const auto& name : trajectory_names()) {
    const auto traj = make_trajectory(name, 10.0);
    for (double t = 0.3; t < 9.8; t += 0.37) {
      const double h = 1e-4;
      const MotionState m = traj->at(t), before = traj->at(t - h), after = traj->at(t + h);
      const Vector3d v_fd = (after.p_world - before.p_world) / (2 * h);
      const Vector3d a_fd = (after.p_world - 2 * m.p_world + before.p_world) / (h * h);
      const Vector3d w_fd = log_so3(before.R_world_body.transpose() * after.R_world_body) / (2 * h);
      EXPECT_LT((m.v_world - v_fd).norm(), 1e-6) << name << " t=" << t;
      EXPECT_LT((m.a_world - a_fd).norm(), 1e-3) << name << " t=" << t;
      EXPECT_LT((m.omega_body - w_fd).norm(), 1e-6) << name << " t=" << t;
      EXPECT_LT((m.R_world_body.transpose() * m.R_world_body - Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_NEAR(m.R_world_body.determinant(), 1.0, 1e-12);
    }
  }
}

TEST(GenerateTrajectory, StartsAndEndsAtRest) {
  for (const auto& name : trajectory_names()) {
    const auto traj = make_trajectory(name, 10.0);
    for (double t : {0.0, 10.0}) {
      const MotionState m = traj->at(t);
      EXPECT_LT(m.v_world.norm(), 1e-12) << name;
      EXPECT_LT(m.omega_body.norm(), 1e-12) << name;
    }
  }
}

TEST(GenerateTrajectory, SweepIsLoopFreeAndOrbitClosesTheLoop) {
  const auto sweep = make_trajectory("sweep", 10.0), orbit = make_trajectory("orbit", 10.0);
  EXPECT_GT((sweep->at(10).p_world - sweep->at(0).p_world).norm(), 1.5);
  // The heading turns by more than 150 degrees: the end view is not the start view.
  auto heading = [](const MotionState& m) {
    return Eigen::Vector2d(m.R_world_body(0, 2), m.R_world_body(1, 2)).normalized();
  };
  EXPECT_LT(heading(sweep->at(0)).dot(heading(sweep->at(10))), std::cos(150 * M_PI / 180));
  EXPECT_LT((orbit->at(10).p_world - orbit->at(0).p_world).norm(), 1e-9);
}

TEST(GenerateTrajectory, CameraLooksForwardAlongZWithYDown) {
  // Sweep at t=0: yaw 200 deg, pitched down 15 deg -> optical axis points to -x and down.
  const MotionState m = make_trajectory("sweep", 10.0)->at(0);
  const Vector3d forward = m.R_world_body.col(2), down = m.R_world_body.col(1);
  EXPECT_LT(forward.x(), -0.85);
  EXPECT_LT(forward.z(), -0.2);
  EXPECT_LT(down.z(), -0.9);  // image y points roughly down in the world
}

TEST(GenerateTrajectory, UnknownNameIsAUsageError) {
  EXPECT_THROW(make_trajectory("spiral", 10.0), slamperf::UsageError);
}

// Integrates exact gyro + accel readings (RK4 on quaternion, velocity, position) from the
// state at t0 and compares with the trajectory at t0 + 0.5 s.
TEST(GenerateTrajectory, IntegratedImuReproducesTheTrajectory) {
  for (const auto& name : trajectory_names()) {
    const auto traj = make_trajectory(name, 10.0);
    const double t0 = 3.0, h = 0.01;
    const MotionState start = traj->at(t0);
    Eigen::Quaterniond q(start.R_world_body);
    Vector3d p = start.p_world, v = start.v_world;
    auto imu = [&](double t, Vector3d& w, Vector3d& f) {
      double g[3], a[3];
      exact_imu(traj->at(t), g, a);
      w = {g[0], g[1], g[2]};
      f = {a[0], a[1], a[2]};
    };
    struct Deriv {
      Eigen::Vector4d dq;
      Vector3d dv, dp;
    };
    auto deriv = [&](const Eigen::Quaterniond& qq, const Vector3d& vv, double t) {
      Vector3d w, f;
      imu(t, w, f);
      const Eigen::Quaterniond dq = qq * Eigen::Quaterniond(0, w.x(), w.y(), w.z());
      return Deriv{0.5 * dq.coeffs(), qq.normalized().toRotationMatrix() * f + kGravityWorld, vv};
    };
    for (int step = 0; step < 50; ++step) {
      const double t = t0 + step * h;
      auto add = [](const Eigen::Quaterniond& a, const Eigen::Vector4d& d, double s) {
        Eigen::Quaterniond r;
        r.coeffs() = a.coeffs() + s * d;
        return r;
      };
      const Deriv k1 = deriv(q, v, t);
      const Deriv k2 = deriv(add(q, k1.dq, h / 2), v + h / 2 * k1.dv, t + h / 2);
      const Deriv k3 = deriv(add(q, k2.dq, h / 2), v + h / 2 * k2.dv, t + h / 2);
      const Deriv k4 = deriv(add(q, k3.dq, h), v + h * k3.dv, t + h);
      q.coeffs() += h / 6 * (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq);
      q.normalize();
      p += h / 6 * (k1.dp + 2 * (v + h / 2 * k1.dv) + 2 * (v + h / 2 * k2.dv) + (v + h * k3.dv));
      v += h / 6 * (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv);
    }
    const MotionState end = traj->at(t0 + 0.5);
    EXPECT_LT((p - end.p_world).norm(), 1e-6) << name;
    EXPECT_LT((v - end.v_world).norm(), 1e-6) << name;
    EXPECT_LT(log_so3(q.toRotationMatrix().transpose() * end.R_world_body).norm(), 1e-7) << name;
    // Sanity: the motion was not trivial.
    EXPECT_GT((end.p_world - start.p_world).norm(), 0.05) << name;
  }
}
