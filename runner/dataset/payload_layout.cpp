#include "runner/dataset/payload_layout.h"

namespace slamperf::dataset {

PixelFormat expected_pixel_format(SensorType type) {
  switch (type) {
    case SensorType::Rgb: return PixelFormat::Rgb8;
    case SensorType::Grey: return PixelFormat::Grey8;
    case SensorType::Depth: return PixelFormat::DepthU16;
    default: return PixelFormat::None;
  }
}

uint64_t fixed_payload_size(const SensorDesc& sensor) {
  switch (sensor.type) {
    case SensorType::Rgb:
    case SensorType::Grey:
    case SensorType::Depth:
      return uint64_t{sensor.camera.width} * sensor.camera.height *
             bytes_per_pixel(sensor.camera.pixel_format);
    case SensorType::Imu: return sizeof(ImuSample);
    case SensorType::GtTrajectory: return sizeof(PoseSample);
    case SensorType::GtPointCloud: return 0;
    case SensorType::Accelerometer: return sizeof(AccelSample);
  }
  return 0;
}

std::string payload_size_problem(const SensorDesc& sensor, uint64_t size) {
  if (sensor.type == SensorType::GtPointCloud) {
    if (size % 12 != 0)
      return "point cloud payload of " + std::to_string(size) + " bytes is not a multiple of 12 (N x 3 float32)";
    return {};
  }
  uint64_t expected = fixed_payload_size(sensor);
  if (size != expected) {
    std::string what = std::to_string(expected) + " bytes";
    if (sensor.type == SensorType::Rgb || sensor.type == SensorType::Grey || sensor.type == SensorType::Depth)
      what += " (" + std::to_string(sensor.camera.width) + "x" + std::to_string(sensor.camera.height) + " " +
              to_string(sensor.camera.pixel_format) + ")";
    return "payload of " + std::to_string(size) + " bytes for sensor '" + sensor.name + "', expected " + what;
  }
  return {};
}

}  // namespace slamperf::dataset
