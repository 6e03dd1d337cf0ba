#include "line_clipper.h"

#include "simd_clones.h"

#include <algorithm>
#include <cmath>

namespace slamperf::kfusion {

namespace {

// The planes' c0 (for a point, with the constant terms) or c1 (for a direction): z >= 1e-4,
// z <= zfar, and u, v within [0, W) x [0, H) (the pixel the per-voxel test rounds to).
struct Planes {
  float fx, fy, cx, cy, W, H, zfar;
  float c(int i, float x, float y, float z, float one) const {
    switch (i) {
      case 0: return z - 1e-4f * one;
      case 1: return zfar * one - z;
      case 2: return fx * x + (cx + 0.5f) * z;
      case 3: return (W - cx - 0.5f) * z - fx * x;
      case 4: return fy * y + (cy + 0.5f) * z;
      default: return (H - cy - 0.5f) * z - fy * y;
    }
  }
};

}  // namespace

LineClipper::LineClipper(Float3 b, const Intrinsics& k, ImageSize size, float zfar)
    : k_(k), zfar_(zfar), W_(static_cast<float>(size.width)), H_(static_cast<float>(size.height)) {
  const Planes planes{k_.fx, k_.fy, k_.cx, k_.cy, W_, H_, zfar_};
  for (int i = 0; i < kPlanes; ++i) {
    const float c1 = planes.c(i, b.x, b.y, b.z, 0.0f);
    slope_[i] = c1 > 0 ? 1 : c1 < 0 ? -1 : 0;
    neg_inv_[i] = c1 != 0 ? -1.0f / c1 : 0.0f;
  }
}

KFUSION_SIMD_CLONES
void LineClipper::ranges(const float* __restrict ax, const float* __restrict ay, const float* __restrict az, int n,
                         int count, int* __restrict first, int* __restrict last) const {
  const Planes planes{k_.fx, k_.fy, k_.cx, k_.cy, W_, H_, zfar_};
  const float top = static_cast<float>(count - 1);
  bool rising[kPlanes], falling[kPlanes], parallel[kPlanes];
  float neg_inv[kPlanes];
  for (int i = 0; i < kPlanes; ++i) {
    rising[i] = slope_[i] > 0;
    falling[i] = slope_[i] < 0;
    parallel[i] = slope_[i] == 0;
    neg_inv[i] = neg_inv_[i];
  }
  // Branch-free per line, the planes written out (the slopes are the same for every line), so
  // GCC vectorises the loop.
  for (int j = 0; j < n; ++j) {
    const float x = ax[j], y = ay[j], z = az[j];
    float lo = 0, hi = top;
    bool inside = true;
    const auto bound = [&](int i, float c0) {
      const float t = c0 * neg_inv[i];
      // std::max / std::min's choices: lo < t ? t : lo, t < hi ? t : hi.
      lo = rising[i] & (lo < t) ? t : lo;
      hi = falling[i] & (t < hi) ? t : hi;
      // Parallel to the plane and outside it: missed. A NaN start (a NaN pose) misses too: its
      // every voxel fails the per-voxel tests.
      inside &= parallel[i] ? c0 >= 0 : c0 == c0;
    };
    bound(0, planes.c(0, x, y, z, 1.0f));
    bound(1, planes.c(1, x, y, z, 1.0f));
    bound(2, planes.c(2, x, y, z, 1.0f));
    bound(3, planes.c(3, x, y, z, 1.0f));
    bound(4, planes.c(4, x, y, z, 1.0f));
    bound(5, planes.c(5, x, y, z, 1.0f));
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
