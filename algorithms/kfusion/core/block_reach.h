// How far the empty space around each block of the occupancy map (tsdf_blocks.h) reaches: per
// block of 8^3 voxels, the Chebyshev distance in blocks to the nearest occupied block, capped
// at kMaxBlockReach (0: the block itself is occupied). A ray sample whose nearest voxel lies in
// a block of reach r >= 1 is empty, and so is every sample whose nearest voxel lies within the
// cube of blocks up to r - 1 from it: the 16-ray march skips to that cube's far face in one
// step (kfusion-cpp's raycast_packets_avx512.cpp, kfusion-opencl's raycast kernel), where the
// occupancy map alone lets it skip one 8^3 block or one 32^3 superblock at a time. The samples
// it skips are the ones march_ray() skips one by one, so the raycast is unchanged.
#pragma once

#include "tsdf_blocks.h"

#include <cstdint>
#include <vector>

namespace slamperf::kfusion {

inline constexpr int kMaxBlockReach = 8;

struct BlockReach {
  // reach[b] for every block b of `g` from the occupancy bytes `occupied` (the blocks' part
  // of the map), then kTailBytes of zeros, so that a 32-bit read at any block's byte stays
  // inside. Allocates only when the grid grows.
  void compute(const uint8_t* occupied, const BlockGrid& g);
  std::vector<uint8_t> reach;

 private:
  std::vector<uint8_t> tmp_, nb_;  // scratch
};

}  // namespace slamperf::kfusion
