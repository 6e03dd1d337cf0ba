// Sensor descriptions and frame payload layouts of a slamperf sequence.
//
// These are the in-memory types shared by the container reader/writer, the converters, the
// generator and the frame loop. Units and conventions follow include/slamperf/plugin.h:
// int64 ns timestamps, raw depth + scale (units per metre), pixel intrinsics with an explicit
// distortion model, row-major 4x4 T_body_sensor extrinsics.
#pragma once

#include <slamperf/plugin.h>

#include <array>
#include <cstdint>
#include <string>

namespace slamperf::dataset {

// Same numbering as slamperf_sensor_type in the plugin ABI.
enum class SensorType : uint8_t {
  Rgb = SLAMPERF_SENSOR_RGB,
  Grey = SLAMPERF_SENSOR_GREY,
  Depth = SLAMPERF_SENSOR_DEPTH,
  Imu = SLAMPERF_SENSOR_IMU,
  GtTrajectory = SLAMPERF_SENSOR_GT_TRAJECTORY,
  GtPointCloud = SLAMPERF_SENSOR_GT_POINTCLOUD,
  Accelerometer = SLAMPERF_SENSOR_ACCELEROMETER,  // accelerometer only: no gyroscope at all
};
inline constexpr SensorType kLastSensorType = SensorType::Accelerometer;
// "rgb", "grey", "depth", "imu", "gt-trajectory", "gt-pointcloud", "accelerometer"
const char* to_string(SensorType type);

// Same numbering as slamperf_distortion_model.
enum class Distortion : uint8_t {
  None = SLAMPERF_DISTORTION_NONE,
  RadTan = SLAMPERF_DISTORTION_RADTAN,           // k1 k2 p1 p2 k3
  Equidistant = SLAMPERF_DISTORTION_EQUIDISTANT,  // k1 k2 k3 k4
};
const char* to_string(Distortion model);  // "none", "radtan", "equidistant"

// Same numbering as slamperf_pixel_format.
enum class PixelFormat : uint8_t {
  None = SLAMPERF_PIXEL_NONE,
  Rgb8 = SLAMPERF_PIXEL_RGB8,
  Grey8 = SLAMPERF_PIXEL_GREY8,
  DepthU16 = SLAMPERF_PIXEL_DEPTH_U16,
};
uint32_t bytes_per_pixel(PixelFormat format);  // 3, 1, 2; 0 for None
const char* to_string(PixelFormat format);     // "none", "rgb8", "grey8", "depth-u16"

using Matrix4 = std::array<double, 16>;  // row-major
constexpr Matrix4 kIdentity4 = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

struct CameraModel {
  uint32_t width = 0;
  uint32_t height = 0;
  PixelFormat pixel_format = PixelFormat::None;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
  Distortion distortion = Distortion::None;
  std::array<double, 5> distortion_coeffs{};  // unused entries are 0
  double depth_scale = 0;                     // Depth only: raw units per metre (TUM: 5000)
};

struct ImuNoise {
  double gyro_noise_density = 0;   // rad/s/sqrt(Hz)
  double gyro_random_walk = 0;     // rad/s^2/sqrt(Hz)
  double accel_noise_density = 0;  // m/s^2/sqrt(Hz)
  double accel_random_walk = 0;    // m/s^3/sqrt(Hz)
};

struct SensorDesc {
  uint16_t id = 0;  // assigned by the writer (index in the sensor table)
  SensorType type = SensorType::Rgb;
  std::string name;  // "rgb", "depth", "cam0", "imu0", "groundtruth", ...
  double rate_hz = 0;  // nominal, 0 if unknown
  Matrix4 T_body_sensor = kIdentity4;
  CameraModel camera;  // Rgb, Grey, Depth
  ImuNoise imu;        // Imu; Accelerometer: the accel fields only (gyro ones stay 0)
};

// ---- Frame payload layouts (all little-endian, tightly packed) ----
//
// Rgb / Grey / Depth: width*height*bytes_per_pixel, row-major, no padding (stride =
//   width*bpp). Depth is uint16 raw units (0 = no measurement).
// Imu: ImuSample (6 float64: gyro xyz rad/s, accel xyz m/s^2) = 48 bytes.
// Accelerometer: AccelSample (3 float64: accel xyz m/s^2) = 24 bytes.
// GtTrajectory: PoseSample (7 float64: tx ty tz qx qy qz qw), T_world_<sensor frame> where the
//   sensor frame is given by the GT sensor's T_body_sensor (identity: the body) = 56 bytes.
// GtPointCloud: N*3 float32 xyz in the world frame (one frame, usually at timestamp 0).
struct ImuSample {
  double gyro[3];
  double accel[3];
};
static_assert(sizeof(ImuSample) == 48);

struct AccelSample {
  double accel[3];
};
static_assert(sizeof(AccelSample) == 24);

struct PoseSample {
  double t[3];
  double q[4];  // x y z w
};
static_assert(sizeof(PoseSample) == 56);

// A usable ground-truth pose: every value finite and the quaternion of unit length to 1e-3
// (TUM ground truth has 4 decimals). A NaN or zero quaternion would make every metric NaN.
bool is_valid_pose(const PoseSample& pose);

}  // namespace slamperf::dataset
