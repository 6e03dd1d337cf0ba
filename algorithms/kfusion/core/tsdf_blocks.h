// Coarse occupancy of the TSDF, shared by both back-ends: one byte per block of 8x8x8 voxels,
// 0 when every voxel of the block still holds the "empty" value (tsdf == kTsdfScale: truncated
// or unseen), 1 when some voxel may differ; then the same one level up, one byte per
// superblock of 32x32x32 voxels. Integration sets the bytes of every block (and superblock) it
// writes a non-empty value into (it never clears one). The raycast then answers "is the nearest
// voxel empty?" from this 32 KiB map (256^3 volume) instead of a cache miss into the 64 MiB
// volume, and strides through an empty superblock without looking at anything, with exactly
// the same answers and samples, so the ray march's result is unchanged.
//
// Layout (one buffer): the blocks' bytes, x fastest, then the superblocks' bytes, then
// kTailBytes of zeros, so a 32-bit read at any byte's offset stays inside the buffer (the
// 16-ray raycast reads the bytes with 32-bit gathers).
#pragma once

#include "kfusion_types.h"

#include <cstdint>
#include <vector>

namespace slamperf::kfusion {

inline constexpr int kBlockShift = 3;  // 8 voxels per block edge
inline constexpr int kBlockSize = 1 << kBlockShift;
inline constexpr int kSuperShift = 5;  // 32 voxels per superblock edge
inline constexpr size_t kTailBytes = 3;

struct BlockGrid {
  int n[3];        // blocks per axis (rounded up)
  int super_n[3];  // superblocks per axis (rounded up)
  explicit BlockGrid(const VolumeShape& v) {
    for (int a = 0; a < 3; ++a) {
      n[a] = (v.res[a] + kBlockSize - 1) >> kBlockShift;
      super_n[a] = (v.res[a] + (1 << kSuperShift) - 1) >> kSuperShift;
    }
  }
  size_t blocks() const { return static_cast<size_t>(n[0]) * static_cast<size_t>(n[1]) * static_cast<size_t>(n[2]); }
  size_t superblocks() const {
    return static_cast<size_t>(super_n[0]) * static_cast<size_t>(super_n[1]) * static_cast<size_t>(super_n[2]);
  }
  size_t bytes() const { return blocks() + superblocks() + kTailBytes; }
  // Byte of the block of voxel (x, y, z).
  size_t index(int x, int y, int z) const {
    return static_cast<size_t>(x >> kBlockShift) +
           static_cast<size_t>(n[0]) * (static_cast<size_t>(y >> kBlockShift) +
                                        static_cast<size_t>(n[1]) * static_cast<size_t>(z >> kBlockShift));
  }
  // Byte of the superblock of voxel (x, y, z) (after all the blocks).
  size_t super_index(int x, int y, int z) const {
    return blocks() + static_cast<size_t>(x >> kSuperShift) +
           static_cast<size_t>(super_n[0]) * (static_cast<size_t>(y >> kSuperShift) +
                                              static_cast<size_t>(super_n[1]) * static_cast<size_t>(z >> kSuperShift));
  }
};

// The occupancy of a whole volume, from scratch (after a volume is written from outside).
inline std::vector<uint8_t> block_occupancy(const Voxel* data, const VolumeShape& v) {
  const BlockGrid g(v);
  std::vector<uint8_t> occ(g.bytes(), 0);
  const int16_t empty = static_cast<int16_t>(kTsdfScale);
  for (int z = 0; z < v.res[2]; ++z)
    for (int y = 0; y < v.res[1]; ++y) {
      const Voxel* row = data + static_cast<size_t>(v.res[0]) * (static_cast<size_t>(y) + static_cast<size_t>(v.res[1]) * static_cast<size_t>(z));
      for (int x = 0; x < v.res[0]; ++x)
        if (row[x].tsdf != empty) occ[g.index(x, y, z)] = occ[g.super_index(x, y, z)] = 1;
    }
  return occ;
}

}  // namespace slamperf::kfusion
