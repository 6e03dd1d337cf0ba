// Shared helpers of the metrics tests: real sample files and synthetic trajectories.
#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <string>

#include "runner/trajectory/trajectory.h"
#include "runner/trajectory/trajectory_io.h"
#include "tests/support/test_support.h"

namespace slamperf::test {

inline std::filesystem::path tum_file(const std::string& name) {
  return shared_data() / "tum_trajectories" / name;
}
inline std::filesystem::path kitti_gt(const std::string& seq) {
  return shared_data() / "kitti_odom_poses/dataset/kitti_odom/gt_poses" / (seq + ".txt");
}
inline std::filesystem::path kitti_result(int example, const std::string& seq) {
  return shared_data() / "kitti_odom_poses/result" / ("example_" + std::to_string(example)) /
         (seq + ".txt");
}

inline Eigen::Isometry3d pose(double x, double y, double z, double yaw = 0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

// n poses at `period_ns`, positions from f(i).
template <class F>
Trajectory make_trajectory(std::size_t n, int64_t period_ns, F f, int64_t start_ns = 0) {
  Trajectory t;
  for (std::size_t i = 0; i < n; ++i)
    t.push_back(start_ns + static_cast<int64_t>(i) * period_ns, f(i));
  return t;
}

}  // namespace slamperf::test
