// kfusion-cpp's raycast march, 16 rays at once in AVX-512 lanes (x86-64 CPUs with AVX-512F).
// One ray's march (march_ray() in tsdf_sampling.h) is a chain of dependent reads and
// branches; in lanes, 16 of those chains advance together, each lane taking exactly its ray's
// steps (the same float sums for t, the same samples), so the distances are bit-identical to
// march_ray()'s, and the gradients at the hits to gradient()'s. test_kfusion_raycast checks that
// on whole raycasts. Through empty space it strides by the blocks' reach (block_reach.h, in
// VolumeView::reach) where march_ray() checks one block or superblock per step: the samples
// it passes over are the ones march_ray() finds empty one by one.
#pragma once

#include "tsdf_sampling.h"

namespace slamperf::kfusion {

// What the rays of one raycast share: the camera's pose in the volume and intrinsics, the image
// width, and the march's two step lengths.
struct RaycastCamera {
  Mat4f pose;
  Intrinsics k;
  int width;
  float step, largestep;
};

// Raycasts image row y, 16 pixels at a time, rays set up and results finished in the lanes too:
// per pixel the reference vertex and normal exactly as CpuBackend::raycast's one-ray loop
// writes them (the hit origin + dir * t and its normalised gradient, or (0, 0, 0) and the
// invalid normal). It reads the tsdf from `v.tsdf` (tsdf_plane.h), which must be set. nullptr
// where this build or CPU has no AVX-512F, or the volume is less than 2 voxels wide along x (the
// march reads the voxels along x in pairs).
using PacketRow = void (*)(const VolumeView& v, const RaycastCamera& camera, int y, Float3* vertex, Float3* normal);
PacketRow packet_row(const VolumeShape& volume);

}  // namespace slamperf::kfusion
