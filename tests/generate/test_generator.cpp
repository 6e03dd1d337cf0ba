// generate_sequence(): what lands in the container, checked against the scene and the
// trajectory it came from.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "runner/common/error.h"
#include "runner/generate/scene.h"
#include "runner/generate/sensor_models.h"
#include "runner/generate/trajectory.h"
#include "tests/generate/generated_sequence.h"
#include "tests/support/test_support.h"

using namespace slamperf::generate;
using namespace slamperf::generate::test;
using slamperf::dataset::Container;
using slamperf::dataset::ImuSample;
using slamperf::dataset::PoseSample;
using slamperf::dataset::SensorType;
using slamperf::test::read_file;
using slamperf::test::TempDir;
using Eigen::Vector3d;

namespace {

template <typename T>
T as(const std::vector<uint8_t>& bytes) {
  T value;
  EXPECT_EQ(bytes.size(), sizeof(T));
  std::memcpy(&value, bytes.data(), sizeof(T));
  return value;
}

std::unique_ptr<Trajectory> trajectory_of(const GeneratorOptions& o) {
  return make_trajectory(o.trajectory, frame_timestamp_ns(o, o.frames - 1) * 1e-9);
}

}  // namespace

TEST(GenerateSequence, WritesEverySensorWithItsParameters) {
  TempDir tmp;
  GeneratorOptions o = small_options();
  o.stereo = o.imu = true;
  o.gt_points = 20000;
  generate_sequence(o, tmp / "seq.spseq");
  const Container c = Container::open(tmp / "seq.spseq");
  std::vector<std::string> names;
  for (const auto& s : c.sensors()) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"rgb", "depth", "cam0", "cam1", "imu0", "groundtruth", "gt-cloud"}));
  const auto* depth = c.find_sensor(SensorType::Depth);
  ASSERT_NE(depth, nullptr);
  EXPECT_EQ(depth->camera.width, 160u);
  EXPECT_EQ(depth->camera.height, 120u);
  EXPECT_EQ(depth->camera.fx, 131.25);
  EXPECT_EQ(depth->camera.cy, 59.5);
  EXPECT_EQ(depth->camera.depth_scale, 5000.0);
  const auto* cam1 = c.find_sensor(SensorType::Grey, 1);
  ASSERT_NE(cam1, nullptr);
  EXPECT_EQ(cam1->T_body_sensor[3], 0.11);
  EXPECT_EQ(cam1->T_body_sensor[7], 0.0);
  EXPECT_EQ(c.find_sensor(SensorType::Grey, 0)->T_body_sensor, slamperf::dataset::kIdentity4);
  for (auto type : {SensorType::Rgb, SensorType::Depth, SensorType::GtTrajectory})
    EXPECT_EQ(c.frames_of(c.find_sensor(type)->id).size(), 6u) << slamperf::dataset::to_string(type);
  // IMU at 200 Hz from 0 to the last frame (5/30 s) inclusive.
  EXPECT_EQ(c.frames_of(c.find_sensor(SensorType::Imu)->id).size(), 34u);
  // Ground truth at every camera frame's timestamp.
  const auto gt = c.ground_truth();
  const auto rgb_frames = c.frames_of(c.find_sensor(SensorType::Rgb)->id);
  ASSERT_EQ(gt.size(), rgb_frames.size());
  for (size_t k = 0; k < gt.size(); ++k) {
    EXPECT_EQ(gt[k].first, c.frame(rgb_frames[k]).timestamp_ns);
    EXPECT_EQ(gt[k].first, frame_timestamp_ns(o, static_cast<int>(k)));
  }
  EXPECT_EQ(gt[1].first, 33333333);
}

TEST(GenerateSequence, GroundTruthPosesAreTheTrajectory) {
  TempDir tmp;
  const GeneratorOptions o = small_options();
  generate_sequence(o, tmp / "seq.spseq");
  const auto gt = Container::open(tmp / "seq.spseq").ground_truth();
  const auto traj = trajectory_of(o);
  for (const auto& [ts, sample] : gt) {
    const MotionState m = traj->at(ts * 1e-9);
    const Pose pose = to_pose(sample);
    EXPECT_LT((pose.t - m.p_world).norm(), 1e-12);
    EXPECT_LT((pose.R - m.R_world_body).norm(), 1e-12);
  }
}

TEST(GenerateSequence, BackProjectedDepthLandsOnTheSceneWithinAMillimetre) {
  TempDir tmp;
  GeneratorOptions o = small_options();
  o.seed = 5;
  generate_sequence(o, tmp / "seq.spseq");
  const Container c = Container::open(tmp / "seq.spseq");
  const Scene scene = Scene::room(o.seed);
  const auto depth = frames_of_type(c, SensorType::Depth);
  const auto gt = c.ground_truth();
  ASSERT_EQ(depth.size(), gt.size());
  double worst = 0;
  size_t valid = 0;
  for (size_t k = 0; k < depth.size(); ++k) {
    const Pose pose = to_pose(gt[k].second);
    ASSERT_EQ(depth[k].size(), 160u * 120u * 2u);
    for (int v = 0; v < 120; ++v)
      for (int u = 0; u < 160; ++u) {
        uint16_t raw;
        std::memcpy(&raw, depth[k].data() + 2 * (v * 160 + u), 2);
        if (raw == 0) continue;
        ++valid;
        const double z = raw / 5000.0;
        const Vector3d p_cam{(u - o.cx) / o.fx * z, (v - o.cy) / o.fy * z, z};
        worst = std::max(worst, scene.distance_to_surface(pose.R * p_cam + pose.t));
      }
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(valid, depth.size() * 160 * 120 * 95 / 100);
}

TEST(GenerateSequence, GroundTruthCloudLiesOnTheScene) {
  TempDir tmp;
  GeneratorOptions o = small_options();
  o.frames = 1;
  o.gt_points = 30000;
  generate_sequence(o, tmp / "seq.spseq");
  const Container c = Container::open(tmp / "seq.spseq");
  const auto clouds = frames_of_type(c, SensorType::GtPointCloud);
  ASSERT_EQ(clouds.size(), 1u);
  ASSERT_EQ(clouds[0].size() % 12, 0u);
  const size_t n = clouds[0].size() / 12;
  EXPECT_GT(n, 24000u);
  EXPECT_LT(n, 31000u);
  const Scene scene = Scene::room(o.seed);
  std::vector<float> xyz(3 * n);
  std::memcpy(xyz.data(), clouds[0].data(), clouds[0].size());
  for (size_t i = 0; i < n; ++i)
    ASSERT_LT(scene.distance_to_surface({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}), 1e-5);
}

// Block matching along rows of cam0/cam1 finds the disparity baseline * fx / z predicted by
// the depth image (cam0 is the depth camera).
TEST(GenerateSequence, StereoDisparityIsBaselineTimesFocalOverDepth) {
  TempDir tmp;
  GeneratorOptions o = small_options();
  o.width = 320, o.height = 240, o.fx = o.fy = 262.5, o.cx = 159.5, o.cy = 119.5;
  o.frames = 2;
  o.stereo = true;
  generate_sequence(o, tmp / "seq.spseq");
  const Container c = Container::open(tmp / "seq.spseq");
  const auto left = frames_of_type(c, SensorType::Grey, 0), right = frames_of_type(c, SensorType::Grey, 1);
  const auto depth = frames_of_type(c, SensorType::Depth);
  constexpr int kHalf = 5, kMaxDisparity = 80;
  int tested = 0, matched = 0;
  for (size_t k = 0; k < left.size(); ++k) {
    auto L = [&](int u, int v) { return static_cast<double>(left[k][static_cast<size_t>(v * o.width + u)]); };
    auto R = [&](int u, int v) { return static_cast<double>(right[k][static_cast<size_t>(v * o.width + u)]); };
    for (int v = kHalf; v < o.height - kHalf; v += 7)
      for (int u = kMaxDisparity + kHalf + 2; u < o.width - kHalf; u += 7) {
        uint16_t raw;
        std::memcpy(&raw, depth[k].data() + 2 * (v * o.width + u), 2);
        if (raw == 0) continue;
        const double expected = o.stereo_baseline_m * o.fx / (raw / 5000.0);
        // Skip flat windows: no texture, no match.
        double mean = 0, var = 0;
        for (int dv = -kHalf; dv <= kHalf; ++dv)
          for (int du = -kHalf; du <= kHalf; ++du) mean += L(u + du, v + dv);
        mean /= (2 * kHalf + 1) * (2 * kHalf + 1);
        for (int dv = -kHalf; dv <= kHalf; ++dv)
          for (int du = -kHalf; du <= kHalf; ++du) var += std::pow(L(u + du, v + dv) - mean, 2);
        if (var / ((2 * kHalf + 1) * (2 * kHalf + 1)) < 50) continue;
        std::vector<double> cost(kMaxDisparity + 1);
        for (int d = 0; d <= kMaxDisparity; ++d) {
          double ssd = 0;
          for (int dv = -kHalf; dv <= kHalf; ++dv)
            for (int du = -kHalf; du <= kHalf; ++du) ssd += std::pow(L(u + du, v + dv) - R(u + du - d, v + dv), 2);
          cost[static_cast<size_t>(d)] = ssd;
        }
        const auto best = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
        double sub = best;
        if (best > 0 && best < kMaxDisparity) {
          const double a = cost[best - 1], b = cost[best], cc = cost[best + 1];
          const double denom = a - 2 * b + cc;
          if (denom > 0) sub += 0.5 * (a - cc) / denom;
        }
        ++tested;
        matched += std::fabs(sub - expected) < 0.5;
      }
  }
  ASSERT_GT(tested, 300);
  EXPECT_GT(matched, tested * 85 / 100) << matched << " of " << tested;
}

// Exact IMU samples from the file, integrated with RK4 over 0.5 s (100 samples), reproduce
// the ground-truth pose of the frame 0.5 s later.
TEST(GenerateSequence, IntegratingTheImuReproducesTheGroundTruth) {
  TempDir tmp;
  GeneratorOptions o = small_options();
  o.width = 32, o.height = 24, o.fx = o.fy = 26.25, o.cx = 15.5, o.cy = 11.5;
  o.frames = 30;
  o.imu = true;
  generate_sequence(o, tmp / "seq.spseq");
  const Container c = Container::open(tmp / "seq.spseq");
  const auto imu_frames = c.frames_of(c.find_sensor(SensorType::Imu)->id);
  std::vector<uint8_t> scratch;
  std::vector<ImuSample> imu;
  for (uint32_t i : imu_frames) {
    ASSERT_EQ(c.frame(i).timestamp_ns, static_cast<int64_t>(imu.size()) * 5'000'000);
    const auto bytes = c.read(i, scratch);
    imu.push_back(as<ImuSample>(std::vector<uint8_t>(bytes.begin(), bytes.end())));
  }
  const auto gt = c.ground_truth();
  // Frames 6 (t = 0.2 s = IMU sample 40) to 21 (t = 0.7 s = sample 140).
  ASSERT_EQ(gt[6].first, 200'000'000);
  ASSERT_EQ(gt[21].first, 700'000'000);
  const Pose start = to_pose(gt[6].second), end = to_pose(gt[21].second);
  const Vector3d v0 = trajectory_of(o)->at(0.2).v_world;  // velocity is not stored in the file

  Eigen::Quaterniond q(start.R);
  Vector3d p = start.t, v = v0;
  const double h = 0.01;  // RK4 step over two IMU intervals: samples j, j+1 (midpoint), j+2
  auto accel_world = [&](const Eigen::Quaterniond& qq, const ImuSample& s) {
    return Vector3d(qq.normalized().toRotationMatrix() * Vector3d(s.accel[0], s.accel[1], s.accel[2]) + kGravityWorld);
  };
  auto qdot = [](const Eigen::Quaterniond& qq, const ImuSample& s) {
    return Eigen::Vector4d(0.5 * (qq * Eigen::Quaterniond(0, s.gyro[0], s.gyro[1], s.gyro[2])).coeffs());
  };
  auto add = [](const Eigen::Quaterniond& a, const Eigen::Vector4d& d, double s) {
    Eigen::Quaterniond r;
    r.coeffs() = a.coeffs() + s * d;
    return r;
  };
  for (int j = 40; j < 140; j += 2) {
    const ImuSample &s0 = imu[static_cast<size_t>(j)], &s1 = imu[static_cast<size_t>(j + 1)],
                    &s2 = imu[static_cast<size_t>(j + 2)];
    const Eigen::Vector4d k1q = qdot(q, s0);
    const Vector3d k1v = accel_world(q, s0);
    const Eigen::Quaterniond q2 = add(q, k1q, h / 2);
    const Eigen::Vector4d k2q = qdot(q2, s1);
    const Vector3d k2v = accel_world(q2, s1);
    const Eigen::Quaterniond q3 = add(q, k2q, h / 2);
    const Eigen::Vector4d k3q = qdot(q3, s1);
    const Vector3d k3v = accel_world(q3, s1);
    const Eigen::Quaterniond q4 = add(q, k3q, h);
    const Eigen::Vector4d k4q = qdot(q4, s2);
    const Vector3d k4v = accel_world(q4, s2);
    p += h / 6 * (v + 2 * (v + h / 2 * k1v) + 2 * (v + h / 2 * k2v) + (v + h * k3v));
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    q.coeffs() += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    q.normalize();
  }
  EXPECT_LT((p - end.t).norm(), 1e-5);
  const Eigen::AngleAxisd rotation_error(q.toRotationMatrix().transpose() * end.R);
  EXPECT_LT(rotation_error.angle(), 1e-5);
  EXPECT_GT((end.t - start.t).norm(), 0.01);  // it did move
}

TEST(GenerateSequence, KinectImuNoiseMatchesTheDeclaredDensities) {
  TempDir tmp;
  GeneratorOptions o = small_options();
  o.width = 16, o.height = 12, o.fx = o.fy = 13.125, o.cx = 7.5, o.cy = 5.5;
  o.frames = 301;  // 10 s: 2001 IMU samples
  o.imu = true;
  o.noise = "kinect";
  generate_sequence(o, tmp / "seq.spseq");
  const Container c = Container::open(tmp / "seq.spseq");
  const auto* imu_sensor = c.find_sensor(SensorType::Imu);
  ASSERT_NE(imu_sensor, nullptr);
  EXPECT_EQ(imu_sensor->imu.gyro_noise_density, kAdis16448.gyro_noise_density);
  EXPECT_EQ(imu_sensor->imu.accel_noise_density, kAdis16448.accel_noise_density);
  const auto traj = trajectory_of(o);
  std::vector<uint8_t> scratch;
  std::vector<double> gyro_err, accel_err;
  for (uint32_t i : c.frames_of(imu_sensor->id)) {
    const auto bytes = c.read(i, scratch);
    ImuSample s;
    std::memcpy(&s, bytes.data(), sizeof s);
    double g[3], a[3];
    exact_imu(traj->at(c.frame(i).timestamp_ns * 1e-9), g, a);
    for (int k = 0; k < 3; ++k) {
      gyro_err.push_back(s.gyro[k] - g[k]);
      accel_err.push_back(s.accel[k] - a[k]);
    }
  }
  // Differences of consecutive errors cancel the slowly walking bias: var = 2 sigma_d^2.
  auto white_sigma = [](const std::vector<double>& e) {
    double sum = 0;
    size_t n = 0;
    for (size_t i = 3; i < e.size(); ++i, ++n) sum += std::pow(e[i] - e[i - 3], 2);
    return std::sqrt(sum / n / 2);
  };
  const double rate = o.imu_rate_hz;
  EXPECT_NEAR(white_sigma(gyro_err) / (kAdis16448.gyro_noise_density * std::sqrt(rate)), 1.0, 0.06);
  EXPECT_NEAR(white_sigma(accel_err) / (kAdis16448.accel_noise_density * std::sqrt(rate)), 1.0, 0.06);
}

TEST(GenerateSequence, SameOptionsGiveTheSameBytesWhateverTheThreadCount) {
  TempDir tmp;
  GeneratorOptions o = small_options();
  o.noise = "kinect";
  o.stereo = o.imu = true;
  o.gt_points = 5000;
  o.threads = 1;
  generate_sequence(o, tmp / "a.spseq");
  o.threads = 3;
  generate_sequence(o, tmp / "b.spseq");
  o.seed = 2;
  generate_sequence(o, tmp / "c.spseq");
  const std::string a = read_file(tmp / "a.spseq"), b = read_file(tmp / "b.spseq"), c = read_file(tmp / "c.spseq");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "same options and seed must give a byte-identical file";
  EXPECT_FALSE(a == c) << "another seed must change the file";
}

TEST(GenerateSequence, BadOptionsAreUsageErrors) {
  TempDir tmp;
  GeneratorOptions o = small_options();
  o.frames = 0;
  EXPECT_THROW(generate_sequence(o, tmp / "x.spseq"), slamperf::UsageError);
  o = small_options();
  o.noise = "gaussian";
  EXPECT_THROW(validate(o), slamperf::UsageError);
  o = small_options();
  o.max_depth_m = 20;  // 20 m * 5000 does not fit uint16
  EXPECT_THROW(validate(o), slamperf::UsageError);
  EXPECT_FALSE(std::filesystem::exists(tmp / "x.spseq"));
}
