#include "runner/dataset/format.h"

namespace slamperf::dataset::format {

uint16_t schema_version(SensorType type) {
  switch (type) {
    case SensorType::Rgb:
    case SensorType::Grey:
    case SensorType::Depth: return kCameraSchema;
    case SensorType::Imu: return kImuSchema;
    case SensorType::GtTrajectory: return kGtTrajectorySchema;
    case SensorType::GtPointCloud: return kGtPointCloudSchema;
    case SensorType::Accelerometer: return kAccelerometerSchema;
  }
  return 0;
}

uint64_t sensor_body_size(SensorType type) {
  if (is_camera(type)) return kCameraBodySize;
  if (type == SensorType::Imu) return kImuBodySize;
  if (type == SensorType::Accelerometer) return kAccelerometerBodySize;
  return 0;
}

bool is_camera(SensorType type) {
  return type == SensorType::Rgb || type == SensorType::Grey || type == SensorType::Depth;
}

bool is_valid_sensor_type(uint8_t raw) { return raw <= static_cast<uint8_t>(kLastSensorType); }

}  // namespace slamperf::dataset::format
