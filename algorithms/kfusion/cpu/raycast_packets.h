// kfusion-cpp's raycast march, 16 rays at once in AVX-512 lanes (x86-64 CPUs with AVX-512F).
// One ray's march (march_ray() in tsdf_sampling.h) is a chain of dependent reads and
// branches; in lanes, 16 of those chains advance together, each lane taking exactly its ray's
// steps (the same float sums for t, the same samples), so the distances are bit-identical to
// march_ray()'s, and the gradients at the hits to gradient()'s. test_kfusion_raycast checks that
// on whole raycasts.
#pragma once

#include "tsdf_sampling.h"

namespace slamperf::kfusion {

// The rays of a packet: origin (shared), unit directions and [tnear, tfar) per lane; a lane with
// tnear >= tfar (no intersection with the volume) gives -1 without marching.
struct RayPacket {
  Float3 origin;
  alignas(64) float dx[16], dy[16], dz[16];
  alignas(64) float tnear[16], tfar[16];
};

// Per lane: the distance to the surface, or -1; where it hit, gradient() at the hit point
// origin + dir * t (the normal before normalising), elsewhere nothing is written.
struct PacketHits {
  alignas(64) float t[16];
  alignas(64) float gx[16], gy[16], gz[16];
};

// Marches the packet's rays (and takes the gradients at their hits). nullptr where this build or
// CPU has no AVX-512F, or the volume is less than 2 voxels wide along x (the march reads the
// voxels along x in pairs).
using PacketMarch = void (*)(const VolumeView& v, const RayPacket& rays, float step, float largestep, PacketHits& out);
PacketMarch packet_march(const VolumeShape& volume);

}  // namespace slamperf::kfusion
