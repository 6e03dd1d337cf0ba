// `slamperf convert tum`: a TUM RGB-D sequence directory (rgb.txt, depth.txt, rgb/, depth/,
// optional groundtruth.txt and accelerometer.txt) to a container.
//
// - RGB and depth are paired with the TUM rule (tum_association.h, options.tum_max_diff_s);
//   both frames of a pair keep their own exact timestamps; unpaired frames are dropped.
// - Camera model per Freiburg camera (freiburg_camera.h): from options.tum_camera or the
//   directory name. Depth: same model (pre-registered), 5000 units per metre.
// - Ground truth: every row of groundtruth.txt at its own rate (T_world_rgb-camera).
// - accelerometer.txt (Kinect accelerometer, m/s^2, no gyroscope): an IMU sensor
//   "accelerometer" whose gyro values are NaN and whose noise parameters are 0 (unknown).
// - A listed image that is missing drops its pair with one warning giving the count.
#pragma once

#include <filesystem>

#include "runner/convert/convert_options.h"

namespace slamperf::convert {

ConvertSummary convert_tum(const std::filesystem::path& dir, const std::filesystem::path& out,
                           const ConvertOptions& options);

}  // namespace slamperf::convert
