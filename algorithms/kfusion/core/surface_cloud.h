// The reconstructed surface as points: zero crossings of the TSDF between neighbouring
// observed voxels, linearly interpolated.
#pragma once

#include "kfusion_types.h"

#include <Eigen/Core>

#include <vector>

namespace slamperf::kfusion {

// xyz triplets in the frame T_out_volume maps to.
std::vector<float> extract_surface(const std::vector<Voxel>& volume, const VolumeShape& shape,
                                   const Eigen::Matrix4d& T_out_volume);

}  // namespace slamperf::kfusion
