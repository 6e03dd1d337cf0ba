// The reconstructed surface as points: zero crossings of the TSDF between neighbouring
// observed voxels, linearly interpolated, written as binary little-endian PLY.
#pragma once

#include "kfusion_types.h"

#include <Eigen/Core>

#include <filesystem>
#include <vector>

namespace slamperf::kfusion {

// xyz triplets in the frame T_out_volume maps to.
std::vector<float> extract_surface(const std::vector<Voxel>& volume, const VolumeShape& shape,
                                   const Eigen::Matrix4d& T_out_volume);

// Throws std::runtime_error naming the file when it cannot be written.
void write_ply(const std::filesystem::path& file, const std::vector<float>& xyz);

}  // namespace slamperf::kfusion
