#include "line_clipper.h"

#include "simd_clones.h"

#include <algorithm>
#include <cmath>

namespace slamperf::kfusion {

float LineClipper::Planes::c(int i, float x, float y, float z, float one) const {
  switch (i) {
    case 0: return z - 1e-4f * one;
    case 1: return zfar * one - z;
    case 2: return fx * x + (cx + 0.5f) * z;
    case 3: return (W - cx - 0.5f) * z - fx * x;
    case 4: return fy * y + (cy + 0.5f) * z;
    default: return (H - cy - 0.5f) * z - fy * y;
  }
}

LineClipper::LineClipper(Float3 b, const Intrinsics& k, ImageSize size, float zfar)
    : planes_{k.fx, k.fy, k.cx, k.cy, static_cast<float>(size.width), static_cast<float>(size.height), zfar} {
  for (int i = 0; i < kPlanes; ++i) {
    const float c1 = planes_.c(i, b.x, b.y, b.z, 0.0f);
    rising_[i] = c1 > 0;
    falling_[i] = c1 < 0;
    parallel_[i] = c1 == 0;
    neg_inv_[i] = c1 != 0 ? -1.0f / c1 : 0.0f;
  }
}

KFUSION_SIMD_CLONES
void LineClipper::ranges(const float* __restrict ax, const float* __restrict ay, const float* __restrict az, int n,
                         int count, int* __restrict first, int* __restrict last) const {
  const float top = static_cast<float>(count - 1);
  // Branch-free per line, the planes written out (the slopes are the same for every line), so
  // GCC vectorises the loop.
  for (int j = 0; j < n; ++j) {
    const float x = ax[j], y = ay[j], z = az[j];
    float lo = 0, hi = top;
    bool inside = true;
    const auto bound = [&](int i, float c0) {
      const float t = c0 * neg_inv_[i];
      // std::max / std::min's choices: lo < t ? t : lo, t < hi ? t : hi.
      lo = rising_[i] & (lo < t) ? t : lo;
      hi = falling_[i] & (t < hi) ? t : hi;
      // Parallel to the plane and outside it: missed. A NaN start (a NaN pose) misses too: its
      // every voxel fails the per-voxel tests.
      inside &= (c0 == c0) & (!parallel_[i] | (c0 >= 0));
    };
    bound(0, planes_.c(0, x, y, z, 1.0f));
    bound(1, planes_.c(1, x, y, z, 1.0f));
    bound(2, planes_.c(2, x, y, z, 1.0f));
    bound(3, planes_.c(3, x, y, z, 1.0f));
    bound(4, planes_.c(4, x, y, z, 1.0f));
    bound(5, planes_.c(5, x, y, z, 1.0f));
    inside &= lo <= hi;
    // Both within [0, top] where the line is inside; 0 elsewhere, so the conversions are defined.
    const float lo_in = inside ? lo : 0.0f, hi_in = inside ? hi : 0.0f;
    const int f = std::max(0, static_cast<int>(std::floor(lo_in)) - 1);
    const int l = std::min(count - 1, static_cast<int>(std::ceil(hi_in)) + 1);
    first[j] = inside ? f : 0;
    last[j] = inside ? l : -1;
  }
}

}  // namespace slamperf::kfusion
