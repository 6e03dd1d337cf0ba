// Reading the sensor.yaml files of the EuRoC ASL layout with yaml-cpp.
#pragma once

#include <filesystem>

#include "runner/dataset/sensor.h"

namespace slamperf::convert {

struct EurocSensorYaml {
  dataset::Matrix4 T_BS = dataset::kIdentity4;  // sensor to body, row-major
  double rate_hz = 0;
  // Cameras only.
  uint32_t width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  dataset::Distortion distortion = dataset::Distortion::None;
  std::array<double, 5> distortion_coeffs{};
  // IMU only.
  dataset::ImuNoise noise;
};

enum class EurocSensorKind { Camera, Imu, Other };

// Throws UserError "<file>: <key>: <problem>" for a missing/ill-typed key or an unsupported
// camera or distortion model.
EurocSensorYaml read_euroc_sensor_yaml(const std::filesystem::path& file, EurocSensorKind kind);

}  // namespace slamperf::convert
