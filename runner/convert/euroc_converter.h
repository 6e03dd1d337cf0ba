// `slamperf convert euroc`: an EuRoC MAV (ASL layout) mav0 directory to a container.
//
// - cam0, cam1, ... (every camN with data.csv): grey cameras; intrinsics, distortion
//   (radial-tangential k1 k2 p1 p2, or equidistant), rate and T_BS from sensor.yaml.
// - imu0: IMU samples (gyro rad/s, accel m/s^2) with the noise densities and random walks of
//   its sensor.yaml.
// - state_groundtruth_estimate0 (optional): the ground-truth trajectory, T_BS from its
//   sensor.yaml.
// Timestamps are the integer nanoseconds of the csv files, unchanged. Images listed in a
// data.csv but missing on disk are skipped with one warning per camera giving the count.
// The parent of mav0 is accepted too.
#pragma once

#include <filesystem>

#include "runner/convert/convert_options.h"

namespace slamperf::convert {

ConvertSummary convert_euroc(const std::filesystem::path& dir, const std::filesystem::path& out,
                             const ConvertOptions& options);

}  // namespace slamperf::convert
