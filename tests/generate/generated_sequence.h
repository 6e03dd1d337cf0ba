// Helpers for the generator tests: generate a small sequence and read it back.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

#include "runner/dataset/container.h"
#include "runner/generate/generator.h"

namespace slamperf::generate::test {

// Small, fast options: 160x120, 6 frames, no GT cloud unless asked.
GeneratorOptions small_options();

struct Pose {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
};
Pose to_pose(const dataset::PoseSample& s);

// The frames of the first sensor of `type`, as bytes.
std::vector<std::vector<uint8_t>> frames_of_type(const dataset::Container& c, dataset::SensorType type,
                                                 size_t nth = 0);

}  // namespace slamperf::generate::test
