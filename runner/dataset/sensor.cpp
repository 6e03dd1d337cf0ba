// Names of the enums in sensor.h and container.h, as printed by `slamperf info` and accepted
// by --compression options.
#include "runner/dataset/sensor.h"

#include <cmath>

#include "runner/common/error.h"
#include "runner/dataset/container.h"

namespace slamperf::dataset {

const char* to_string(SensorType type) {
  switch (type) {
    case SensorType::Rgb: return "rgb";
    case SensorType::Grey: return "grey";
    case SensorType::Depth: return "depth";
    case SensorType::Imu: return "imu";
    case SensorType::GtTrajectory: return "gt-trajectory";
    case SensorType::GtPointCloud: return "gt-pointcloud";
    case SensorType::Accelerometer: return "accelerometer";
  }
  return "unknown";
}

const char* to_string(Distortion model) {
  switch (model) {
    case Distortion::None: return "none";
    case Distortion::RadTan: return "radtan";
    case Distortion::Equidistant: return "equidistant";
  }
  return "unknown";
}

const char* to_string(PixelFormat format) {
  switch (format) {
    case PixelFormat::None: return "none";
    case PixelFormat::Rgb8: return "rgb8";
    case PixelFormat::Grey8: return "grey8";
    case PixelFormat::DepthU16: return "depth-u16";
  }
  return "unknown";
}

uint32_t bytes_per_pixel(PixelFormat format) {
  switch (format) {
    case PixelFormat::Rgb8: return 3;
    case PixelFormat::Grey8: return 1;
    case PixelFormat::DepthU16: return 2;
    case PixelFormat::None: return 0;
  }
  return 0;
}

const char* to_string(Compression c) {
  switch (c) {
    case Compression::None: return "none";
    case Compression::Lz4: return "lz4";
    case Compression::Zstd: return "zstd";
  }
  return "unknown";
}

Compression parse_compression(const std::string& name) {
  if (name == "none") return Compression::None;
  if (name == "lz4") return Compression::Lz4;
  if (name == "zstd") return Compression::Zstd;
  throw UserError("unknown compression '" + name + "' (expected none, lz4 or zstd)");
}

bool is_valid_pose(const PoseSample& p) {
  for (double v : p.t)
    if (!std::isfinite(v)) return false;
  for (double v : p.q)
    if (!std::isfinite(v)) return false;
  const double n = std::sqrt(p.q[0] * p.q[0] + p.q[1] * p.q[1] + p.q[2] * p.q[2] + p.q[3] * p.q[3]);
  return std::abs(n - 1.0) < 1e-3;
}

}  // namespace slamperf::dataset
