// The synthetic sequence generator behind `slamperf generate`.
//
// A deterministic (seeded) indoor scene — a 5 x 4 x 3 m room with textured walls, floor and
// ceiling and several boxes, a sphere and a cylinder — ray cast exactly into RGB-D frames,
// optionally stereo grey and a 200 Hz IMU consistent with the trajectory, plus the exact
// ground-truth trajectory and a ground-truth point cloud sampled from the scene surfaces.
//
// Conventions: world frame z up (floor z = 0); camera frame x right, y down, z forward;
// T_world_body is the pose of the rgb/depth camera (T_body_sensor = identity for rgb, depth,
// cam0 and imu; cam1 sits stereo_baseline_m along +x of the body). docs/generate.md describes
// the scene and trajectories.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace slamperf::generate {

struct GeneratorOptions {
  int frames = 300;
  int width = 640, height = 480;
  double fx = 525, fy = 525, cx = 319.5, cy = 239.5;
  std::string trajectory = "sweep";  // see trajectory_names()
  std::string noise = "none";        // "none" (exact) or "kinect"
  bool stereo = false;               // add grey cam0 (= body) and cam1 (+baseline along x)
  bool imu = false;                  // add a 200 Hz IMU
  uint64_t seed = 1;                 // textures and noise; geometry and path do not change
  double rate_hz = 30;               // camera frame rate
  double imu_rate_hz = 200;
  double stereo_baseline_m = 0.11;
  double depth_scale = 5000;         // raw depth units per metre
  double min_depth_m = 0.4;          // depth is 0 outside [min_depth_m, max_depth_m]
  double max_depth_m = 8.0;
  int gt_points = 200000;            // approximate size of the ground-truth point cloud
  std::string compression = "lz4";   // "none", "lz4", "zstd" (images only)
  int compression_level = 0;         // 0 = the codec's default
  int threads = 0;                   // 0 = all hardware threads
};

// Names accepted by GeneratorOptions::trajectory ("sweep", "orbit").
std::vector<std::string> trajectory_names();
// Names accepted by GeneratorOptions::noise ("none", "kinect").
std::vector<std::string> noise_names();

// Throws UsageError naming the offending option (frames <= 0, unknown trajectory, ...).
void validate(const GeneratorOptions& options);

// Timestamp (ns) of camera frame `index` at options.rate_hz; the first frame is at 0.
int64_t frame_timestamp_ns(const GeneratorOptions& options, int index);

// Renders the whole sequence and writes it as one container to `out`. Throws UserError on
// bad options or when the file cannot be written. Same options -> byte-identical file.
void generate_sequence(const GeneratorOptions& options, const std::filesystem::path& out);

}  // namespace slamperf::generate
