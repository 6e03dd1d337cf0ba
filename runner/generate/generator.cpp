#include "runner/generate/generator.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>
#include <sstream>
#include <thread>

#include "runner/common/error.h"
#include "runner/dataset/container.h"
#include "runner/generate/frame_synthesis.h"
#include "runner/generate/hash_random.h"
#include "runner/generate/ordered_pipeline.h"

namespace slamperf::generate {
namespace {

using dataset::SensorDesc;
using dataset::SensorType;

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

dataset::Matrix4 translation_matrix(const Eigen::Vector3d& t) {
  dataset::Matrix4 m = dataset::kIdentity4;
  m[3] = t.x();
  m[7] = t.y();
  m[11] = t.z();
  return m;
}

dataset::PoseSample pose_sample(const MotionState& s) {
  Eigen::Quaterniond q(s.R_world_body);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;  // canonical sign: the same pose always gives the same bytes
  return {{s.p_world.x(), s.p_world.y(), s.p_world.z()}, {q.x(), q.y(), q.z(), q.w()}};
}

template <typename T>
std::span<const uint8_t> bytes_of(const std::vector<T>& v) {
  return {reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(T)};
}
template <typename T>
std::span<const uint8_t> bytes_of_value(const T& v) {
  return {reinterpret_cast<const uint8_t*>(&v), sizeof(T)};
}

SensorDesc camera_sensor(SensorType type, const char* name, const GeneratorOptions& o,
                         dataset::PixelFormat format) {
  SensorDesc s;
  s.type = type;
  s.name = name;
  s.rate_hz = o.rate_hz;
  s.camera.width = static_cast<uint32_t>(o.width);
  s.camera.height = static_cast<uint32_t>(o.height);
  s.camera.pixel_format = format;
  s.camera.fx = o.fx;
  s.camera.fy = o.fy;
  s.camera.cx = o.cx;
  s.camera.cy = o.cy;
  if (type == SensorType::Depth) s.camera.depth_scale = o.depth_scale;
  return s;
}

std::string describe(const GeneratorOptions& o) {
  std::ostringstream s;
  s << "frames=" << o.frames << " size=" << o.width << "x" << o.height << " fx=" << o.fx
    << " fy=" << o.fy << " cx=" << o.cx << " cy=" << o.cy << " trajectory=" << o.trajectory
    << " noise=" << o.noise << " stereo=" << o.stereo << " imu=" << o.imu << " seed=" << o.seed
    << " rate_hz=" << o.rate_hz << " gt_points=" << o.gt_points;
  return s.str();
}

}  // namespace

std::vector<std::string> noise_names() { return {"none", "kinect"}; }

void validate(const GeneratorOptions& o) {
  auto fail = [](const std::string& message) { throw UsageError(message); };
  if (o.frames < 1) fail("--frames must be at least 1 (got " + std::to_string(o.frames) + ")");
  if (o.width < 8 || o.height < 8 || o.width > 8192 || o.height > 8192)
    fail("--size must be between 8x8 and 8192x8192 (got " + std::to_string(o.width) + "x" +
         std::to_string(o.height) + ")");
  if (!(o.fx > 0) || !(o.fy > 0)) fail("focal lengths must be positive");
  if (!(o.rate_hz > 0) || o.rate_hz > 1000) fail("--rate must be in (0, 1000] Hz");
  if (!(o.imu_rate_hz >= o.rate_hz) || o.imu_rate_hz > 10000)
    fail("IMU rate must be at least the camera rate and at most 10 kHz");
  if (!contains(trajectory_names(), o.trajectory))
    fail("--trajectory: unknown trajectory '" + o.trajectory + "' (valid: " + join(trajectory_names()) + ")");
  if (!contains(noise_names(), o.noise))
    fail("--noise: unknown noise model '" + o.noise + "' (valid: " + join(noise_names()) + ")");
  if (!contains({"none", "lz4", "zstd"}, o.compression))
    fail("--compression: unknown codec '" + o.compression + "' (valid: none, lz4, zstd)");
  if (!(o.depth_scale > 0) || !(o.min_depth_m > 0) || !(o.max_depth_m > o.min_depth_m) ||
      o.max_depth_m * o.depth_scale > 65535)
    fail("depth range/scale must satisfy 0 < min < max and max * scale <= 65535");
  if (!(o.stereo_baseline_m > 0)) fail("stereo baseline must be positive");
  if (o.gt_points < 0 || o.gt_points > 50'000'000) fail("--gt-points must be in [0, 50000000]");
  if (o.threads < 0) fail("--threads must not be negative");
}

int64_t frame_timestamp_ns(const GeneratorOptions& o, int index) {
  return std::llround(static_cast<double>(index) * 1e9 / o.rate_hz);
}

void generate_sequence(const GeneratorOptions& o, const std::filesystem::path& out) {
  validate(o);
  const Scene scene = Scene::room(o.seed);
  const double duration_s = static_cast<double>(frame_timestamp_ns(o, std::max(1, o.frames - 1))) * 1e-9;
  const auto trajectory = make_trajectory(o.trajectory, duration_s);
  const FrameSynthesizer synthesizer(o, scene, *trajectory);
  const bool noisy = o.noise == "kinect";

  dataset::WriterOptions writer_options;
  writer_options.compression = dataset::parse_compression(o.compression);
  writer_options.level = o.compression_level;
  dataset::ContainerWriter writer(out, writer_options);

  const uint16_t rgb_id = writer.add_sensor(camera_sensor(SensorType::Rgb, "rgb", o, dataset::PixelFormat::Rgb8));
  const uint16_t depth_id =
      writer.add_sensor(camera_sensor(SensorType::Depth, "depth", o, dataset::PixelFormat::DepthU16));
  uint16_t cam0_id = 0, cam1_id = 0, imu_id = 0;
  if (o.stereo) {
    cam0_id = writer.add_sensor(camera_sensor(SensorType::Grey, "cam0", o, dataset::PixelFormat::Grey8));
    SensorDesc cam1 = camera_sensor(SensorType::Grey, "cam1", o, dataset::PixelFormat::Grey8);
    cam1.T_body_sensor = translation_matrix(synthesizer.stereo_offset());
    cam1_id = writer.add_sensor(cam1);
  }
  const ImuNoiseModel imu_noise = noisy ? kAdis16448 : ImuNoiseModel{};
  if (o.imu) {
    SensorDesc imu;
    imu.type = SensorType::Imu;
    imu.name = "imu0";
    imu.rate_hz = o.imu_rate_hz;
    imu.imu = {imu_noise.gyro_noise_density, imu_noise.gyro_random_walk,
               imu_noise.accel_noise_density, imu_noise.accel_random_walk};
    imu_id = writer.add_sensor(imu);
  }
  SensorDesc gt;
  gt.type = SensorType::GtTrajectory;
  gt.name = "groundtruth";
  gt.rate_hz = o.rate_hz;
  const uint16_t gt_id = writer.add_sensor(gt);
  uint16_t cloud_id = 0;
  if (o.gt_points > 0) {
    SensorDesc cloud;
    cloud.type = SensorType::GtPointCloud;
    cloud.name = "gt-cloud";
    cloud_id = writer.add_sensor(cloud);
  }

  writer.set_metadata("source", "slamperf generate");
  writer.set_metadata("generator.scene", "room-5x4x3-v1");
  writer.set_metadata("generator.options", describe(o));

  if (o.gt_points > 0) {
    const std::vector<Eigen::Vector3f> cloud = scene.sample_surface(o.gt_points);
    std::vector<float> xyz;
    xyz.reserve(3 * cloud.size());
    for (const auto& p : cloud) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    writer.add_frame(cloud_id, 0, bytes_of(xyz));
  }

  // IMU samples up to each frame's time are written just before it, keeping the file in
  // time order for streaming readers.
  const int64_t last_frame_ns = frame_timestamp_ns(o, o.frames - 1);
  ImuNoiseGenerator imu_noise_generator(imu_noise, o.imu_rate_hz, noise_key(o.seed, NoiseStream::Imu, 0));
  uint64_t next_imu = 0;
  auto write_imu_until = [&](int64_t until_ns) {
    for (;; ++next_imu) {
      const int64_t ts = std::llround(static_cast<double>(next_imu) * 1e9 / o.imu_rate_hz);
      if (ts > until_ns) return;
      dataset::ImuSample sample;
      exact_imu(trajectory->at(static_cast<double>(ts) * 1e-9), sample.gyro, sample.accel);
      if (noisy) imu_noise_generator.apply(next_imu, sample.gyro, sample.accel);
      writer.add_frame(imu_id, ts, bytes_of_value(sample));
    }
  };

  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int workers = o.threads > 0 ? o.threads : static_cast<int>(hw);
  std::vector<FrameImages> slots(static_cast<size_t>(2 * workers));
  run_ordered_pipeline<FrameImages>(
      o.frames, workers, slots, [&](int index, FrameImages& f) { synthesizer.synthesize(index, f); },
      [&](int index, const FrameImages& f) {
        const int64_t ts = frame_timestamp_ns(o, index);
        if (o.imu) write_imu_until(ts);
        const dataset::PoseSample pose = pose_sample(f.state);
        writer.add_frame(gt_id, ts, bytes_of_value(pose));
        writer.add_frame(rgb_id, ts, bytes_of(f.rgb));
        writer.add_frame(depth_id, ts, bytes_of(f.depth));
        if (o.stereo) {
          writer.add_frame(cam0_id, ts, bytes_of(f.grey0));
          writer.add_frame(cam1_id, ts, bytes_of(f.grey1));
        }
      });
  if (o.imu) write_imu_until(last_frame_ns);
  writer.finish();
}

}  // namespace slamperf::generate
