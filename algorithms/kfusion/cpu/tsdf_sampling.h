// Reading the TSDF at arbitrary points (trilinear, nearest) and the raycast's march; used by
// raycast and rendering on the CPU.
// opencl/kfusion_kernels.cl implements the same functions in OpenCL C.
#pragma once

#include "kfusion_types.h"
#include "tsdf_blocks.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>

namespace slamperf::kfusion {

struct VolumeView {
  const Voxel* data;
  const uint8_t* occupied;  // tsdf_blocks.h, or null: then every block counts as occupied
  const uint8_t* super_occupied;
  // block_reach.h's map, for the 16-ray march (raycast_packets.h), or null: then it counts
  // every block as occupied.
  const uint8_t* reach = nullptr;
  // The voxels' tsdf as a plane (tsdf_plane.h): what the 16-ray march reads (it needs one).
  const int16_t* tsdf = nullptr;
  int res[3];
  int blocks[3];
  int supers[3];
  float dim[3];
  float scale[3];  // res / dim: voxels per metre (a multiply per sample instead of a divide)
  float voxel[3];  // dim / res
  VolumeView(const Voxel* d, const VolumeShape& s, const uint8_t* occ = nullptr)
      : data(d), occupied(occ), super_occupied(occ ? occ + BlockGrid(s).blocks() : nullptr) {
    const BlockGrid g(s);
    for (int a = 0; a < 3; ++a) {
      res[a] = s.res[a];
      blocks[a] = g.n[a];
      supers[a] = g.super_n[a];
      dim[a] = s.dim[a];
      scale[a] = static_cast<float>(s.res[a]) / s.dim[a];
      voxel[a] = s.dim[a] / static_cast<float>(s.res[a]);
    }
  }
  float vox(int x, int y, int z) const {
    return static_cast<float>(data[x + res[0] * (y + res[1] * z)].tsdf) * (1.0f / kTsdfScale);
  }
};

// One axis of a trilinear read: the two voxel indices (clamped into the volume) around
// coordinate `pos` (metres) and the weight of the upper one; voxel centres at (i + 0.5) * size.
struct Axis {
  int i0, i1;
  float f;
  Axis(float pos, float scale, int res) {
    const float s = pos * scale - 0.5f;
    const float b = std::floor(s);
    f = s - b;
    i0 = std::clamp(static_cast<int>(b), 0, res - 1);
    i1 = std::clamp(static_cast<int>(b) + 1, 0, res - 1);
  }
};

// The trilinear TSDF from its three axes (x first, then y, then z).
inline float trilinear(const VolumeView& v, const Axis& x, const Axis& y, const Axis& z) {
  const float c00 = v.vox(x.i0, y.i0, z.i0) * (1 - x.f) + v.vox(x.i1, y.i0, z.i0) * x.f;
  const float c10 = v.vox(x.i0, y.i1, z.i0) * (1 - x.f) + v.vox(x.i1, y.i1, z.i0) * x.f;
  const float c01 = v.vox(x.i0, y.i0, z.i1) * (1 - x.f) + v.vox(x.i1, y.i0, z.i1) * x.f;
  const float c11 = v.vox(x.i0, y.i1, z.i1) * (1 - x.f) + v.vox(x.i1, y.i1, z.i1) * x.f;
  const float c0 = c00 * (1 - y.f) + c10 * y.f;
  const float c1 = c01 * (1 - y.f) + c11 * y.f;
  return c0 * (1 - z.f) + c1 * z.f;
}

// Trilinear TSDF at `pos` (metres, volume frame).
inline float interp(const VolumeView& v, Float3 pos) {
  return trilinear(v, Axis(pos.x, v.scale[0], v.res[0]), Axis(pos.y, v.scale[1], v.res[1]),
                   Axis(pos.z, v.scale[2], v.res[2]));
}

// True when voxel (x, y, z) holds the "empty" value 1 (truncated or unseen), so a raycast may
// keep its large step without the trilinear read. A block whose occupancy byte is 0 is empty
// throughout: answered without touching the volume.
inline bool voxel_is_empty(const VolumeView& v, int x, int y, int z) {
  if (v.occupied &&
      !v.occupied[(x >> kBlockShift) + v.blocks[0] * ((y >> kBlockShift) + v.blocks[1] * (z >> kBlockShift))])
    return true;
  return v.data[x + v.res[0] * (y + v.res[1] * z)].tsdf == static_cast<int16_t>(kTsdfScale);
}

// The voxel nearest to `pos` (clamped into the volume).
inline void nearest_voxel(const VolumeView& v, Float3 pos, int& x, int& y, int& z) {
  x = std::clamp(static_cast<int>(pos.x * v.scale[0]), 0, v.res[0] - 1);
  y = std::clamp(static_cast<int>(pos.y * v.scale[1]), 0, v.res[1] - 1);
  z = std::clamp(static_cast<int>(pos.z * v.scale[2]), 0, v.res[2] - 1);
}

inline bool nearest_is_empty(const VolumeView& v, Float3 pos) {
  int x, y, z;
  nearest_voxel(v, pos, x, y, z);
  return voxel_is_empty(v, x, y, z);
}

inline bool superblock_is_empty(const VolumeView& v, int x, int y, int z) {
  return v.super_occupied &&
         !v.super_occupied[(x >> kSuperShift) +
                           v.supers[0] * ((y >> kSuperShift) + v.supers[1] * (z >> kSuperShift))];
}

// Distance along the ray at which it leaves the superblock of voxel (x, y, z), less a margin of
// 1/100 voxel: every sample before it maps to a voxel of that superblock (or, outside the
// volume, is clamped to one).
inline float superblock_exit(const VolumeView& v, Float3 origin, Float3 dir, int x, int y, int z) {
  const int idx[3] = {x >> kSuperShift, y >> kSuperShift, z >> kSuperShift};
  const float o[3] = {origin.x, origin.y, origin.z}, d[3] = {dir.x, dir.y, dir.z};
  float t = INFINITY;
  for (int a = 0; a < 3; ++a) {
    const float lo = static_cast<float>(idx[a] << kSuperShift) * v.voxel[a];
    const float hi = static_cast<float>((idx[a] + 1) << kSuperShift) * v.voxel[a];
    if (d[a] > 0) t = std::min(t, (hi - o[a]) / d[a]);
    else if (d[a] < 0) t = std::min(t, (lo - o[a]) / d[a]);
  }
  return t - 0.01f * std::min({v.voxel[0], v.voxel[1], v.voxel[2]});
}

// Gradient of the TSDF by central differences one voxel apart (the surface normal): the six
// samples interp(pos +- one voxel along an axis), each with exactly interp()'s arithmetic, but
// a sample moved along one axis has pos's indices and weights on the other two, so those are
// worked out once instead of six times.
inline Float3 gradient(const VolumeView& v, Float3 pos) {
  const float hx = v.voxel[0], hy = v.voxel[1], hz = v.voxel[2];
  const Axis x(pos.x, v.scale[0], v.res[0]), y(pos.y, v.scale[1], v.res[1]), z(pos.z, v.scale[2], v.res[2]);
  return {trilinear(v, Axis(pos.x + hx, v.scale[0], v.res[0]), y, z) -
              trilinear(v, Axis(pos.x - hx, v.scale[0], v.res[0]), y, z),
          trilinear(v, x, Axis(pos.y + hy, v.scale[1], v.res[1]), z) -
              trilinear(v, x, Axis(pos.y - hy, v.scale[1], v.res[1]), z),
          trilinear(v, x, y, Axis(pos.z + hz, v.scale[2], v.res[2])) -
              trilinear(v, x, y, Axis(pos.z - hz, v.scale[2], v.res[2]))};
}

// Distance along the unit ray where it first crosses the surface, or -1 (SLAMBench's march:
// large steps while far from the surface, one voxel near it, then linear interpolation).
inline float march_ray(const VolumeView& v, Float3 origin, Float3 dir, float tnear, float tfar,
                       float step, float largestep) {
  float t = tnear;
  float f_t = interp(v, origin + dir * t);
  if (!(f_t > 0)) return -1;
  float stepsize = largestep;
  float t_prev = t;
  bool prev_exact = true;  // f_t was read at t_prev (not skipped by nearest_is_empty)
  for (t += stepsize; t < tfar; t += stepsize) {
    const Float3 pos = origin + dir * t;
    if (stepsize == largestep) {
      int x, y, z;
      nearest_voxel(v, pos, x, y, z);
      if (superblock_is_empty(v, x, y, z)) {
        // The samples still inside this superblock are empty too: take the same steps
        // (same float sums) to the last of them without looking at any.
        const float t_exit = superblock_exit(v, origin, dir, x, y, z);
        for (float tn = t + stepsize; tn < t_exit && tn < tfar; tn += stepsize) t = tn;
        t_prev = t;
        prev_exact = false;
        continue;
      }
      if (voxel_is_empty(v, x, y, z)) {
        t_prev = t;
        prev_exact = false;
        continue;
      }
    }
    const float f_tt = interp(v, pos);
    if (f_tt < 0) {
      if (!prev_exact) {  // overshot past skipped samples: resume from the last one, finely
        t = t_prev;
        f_t = interp(v, origin + dir * t);
        if (!(f_t > 0)) return t;
        prev_exact = true;
        stepsize = step;
        continue;
      }
      return t + stepsize * f_tt / (f_t - f_tt);
    }
    stepsize = f_tt < 0.8f ? step : largestep;
    f_t = f_tt;
    t_prev = t;
    prev_exact = true;
  }
  return -1;
}

}  // namespace slamperf::kfusion
