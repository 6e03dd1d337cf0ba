// Where integration can write, as a pyramid in volume coordinates; both back-ends narrow the
// voxels they visit with it (kfusion-cpp per slice, kfusion-opencl its NDRange).
#pragma once

#include "kfusion_types.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>

namespace slamperf::kfusion {

// The view frustum (depth up to zfar) as a pyramid in volume coordinates: the camera centre
// and the four image corners at depth zfar. Every voxel integration can update lies inside it.
struct FrustumPyramid {
  Float3 apex, corner[4];
  FrustumPyramid(const Mat4f& camera_to_volume, const Intrinsics& k, ImageSize size, float zfar) {
    apex = translation(camera_to_volume);
    // The pixel bounds of the per-voxel test: fu = fx x/z + cx + 0.5 in [0, W).
    const float u0 = (-k.cx - 0.5f) / k.fx, u1 = (static_cast<float>(size.width) - k.cx - 0.5f) / k.fx;
    const float v0 = (-k.cy - 0.5f) / k.fy, v1 = (static_cast<float>(size.height) - k.cy - 0.5f) / k.fy;
    const float u[4] = {u0, u1, u1, u0}, v[4] = {v0, v0, v1, v1};
    for (int i = 0; i < 4; ++i) corner[i] = transform(camera_to_volume, Float3{u[i] * zfar, v[i] * zfar, zfar});
  }
  // The y extent of the pyramid's cross-section with the plane z = zc (volume coordinates): the
  // section of a convex solid is spanned by the points where its edges cross the plane.
  // False when the plane misses the pyramid.
  bool y_range_at(float zc, float& ylo, float& yhi) const {
    ylo = INFINITY;
    yhi = -INFINITY;
    auto edge = [&](Float3 p, Float3 q) {
      if ((p.z - zc) * (q.z - zc) > 0) return;  // both on one side
      const float dz = q.z - p.z;
      const float y = dz != 0 ? p.y + (q.y - p.y) * ((zc - p.z) / dz) : p.y;
      ylo = std::min({ylo, y, dz != 0 ? y : q.y});
      yhi = std::max({yhi, y, dz != 0 ? y : q.y});
    };
    for (int i = 0; i < 4; ++i) {
      edge(apex, corner[i]);
      edge(corner[i], corner[(i + 1) % 4]);
    }
    return ylo <= yhi;
  }
  // The voxels whose centres can lie inside: index bounds per axis of the pyramid's bounding
  // box, with two voxels of margin for rounding, clamped to the volume. False when the box
  // misses the volume.
  bool voxel_bounds(const VolumeShape& v, int lo[3], int hi[3]) const {
    for (int a = 0; a < 3; ++a) {
      float mn = component(apex, a), mx = mn;
      for (const Float3& c : corner) {
        mn = std::min(mn, component(c, a));
        mx = std::max(mx, component(c, a));
      }
      if (!index_range(v, a, mn, mx, lo[a], hi[a])) return false;
    }
    return true;
  }
  // The lines y0..y1 of voxel slice z whose centres can lie inside (the slice's cross-section,
  // with the same margin). False when the slice misses the pyramid.
  bool slice_lines(const VolumeShape& v, int z, int& y0, int& y1) const {
    float ylo, yhi;
    return y_range_at((static_cast<float>(z) + 0.5f) * v.voxel_size(2), ylo, yhi) && index_range(v, 1, ylo, yhi, y0, y1);
  }

 private:
  static float component(Float3 p, int a) { return a == 0 ? p.x : a == 1 ? p.y : p.z; }
  // Voxel indices along axis a whose centres ((i + 0.5) voxel sizes) lie in [mn, mx] metres,
  // widened by two voxels for rounding and clamped to the volume; false when empty (or NaN).
  static bool index_range(const VolumeShape& v, int a, float mn, float mx, int& lo, int& hi) {
    const float scale = static_cast<float>(v.res[a]) / v.dim[a];
    lo = std::max(0, static_cast<int>(std::floor(mn * scale - 0.5f)) - 2);
    hi = std::min(v.res[a] - 1, static_cast<int>(std::ceil(mx * scale - 0.5f)) + 2);
    return mn <= mx && lo <= hi;
  }
};

}  // namespace slamperf::kfusion
