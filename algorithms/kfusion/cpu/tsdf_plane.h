// The volume's tsdf values alone, as a plane of int16 (x fastest, like the voxels), for
// kfusion-cpp's 16-ray raycast: a 32-bit gather element there holds two neighbours along x,
// the pair a trilinear read needs, where a pair of 32-bit voxels takes a 64-bit element (twice
// the gathers for the same pairs; the maps are bit-identical).
// The integration kernels keep it equal to the voxels' tsdf (RowKernel's tsdf_row); it exists
// only where the 16-ray raycast runs (a third more memory than the voxels alone).
#pragma once

#include "kfusion_types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace slamperf::kfusion {

// Entries after the last voxel's, so a 32-bit read at any voxel's index stays inside.
inline constexpr size_t kTsdfPlaneTail = 1;

// The plane of `voxels` voxels, all empty.
inline std::vector<int16_t> empty_tsdf_plane(size_t voxels) {
  return std::vector<int16_t>(voxels + kTsdfPlaneTail, static_cast<int16_t>(kTsdfScale));
}

// The plane of the `plane.size() - kTsdfPlaneTail` voxels from `volume`.
inline void fill_tsdf_plane(const Voxel* volume, std::vector<int16_t>& plane) {
  for (size_t i = 0; i + kTsdfPlaneTail < plane.size(); ++i) plane[i] = volume[i].tsdf;
}

}  // namespace slamperf::kfusion
