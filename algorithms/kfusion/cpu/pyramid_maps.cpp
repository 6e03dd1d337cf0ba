#include "pyramid_maps.h"

#include "simd_clones.h"

#include <cmath>

namespace slamperf::kfusion {

static_assert(sizeof(Float3) == 3 * sizeof(float), "the maps are read and written as packed floats");

KFUSION_SIMD_CLONES
void half_sample_row(const float* __restrict in, int in_width, int W, float* __restrict out) {
  const float* __restrict below = in + in_width;
  for (int x = 0; x < W; ++x) {
    const float c = in[2 * x];
    const float v[4] = {c, in[2 * x + 1], below[2 * x], below[2 * x + 1]};
    // A sample outside the range adds exactly 0 (the sum starts at +0 and only grows).
    float sum = 0, n = 0;
    for (float s : v) {
      const bool ok = (s > 0) & (std::fabs(s - c) < 3 * kBilateralDelta);
      sum += ok ? s : 0.0f;
      n += ok ? 1.0f : 0.0f;
    }
    out[x] = c > 0 ? sum / n : 0.0f;  // c > 0 counts itself, so n >= 1 there
  }
}

KFUSION_SIMD_CLONES
void vertex_row(const float* __restrict depth, int W, int y, const Intrinsics& k, Float3* out_vertices) {
  float* __restrict out = &out_vertices[0].x;
  const float fx = k.fx, fy = k.fy, cx = k.cx;
  const float vy = static_cast<float>(y) - k.cy;
  for (int x = 0; x < W; ++x) {
    const float z = depth[x];
    const bool ok = z > 0;
    out[3 * x] = ok ? z * (static_cast<float>(x) - cx) / fx : 0.0f;
    out[3 * x + 1] = ok ? z * vy / fy : 0.0f;
    out[3 * x + 2] = ok ? z : 0.0f;
  }
}

namespace {

// The normal at one pixel from its four neighbours (vec3.h's cross and length, component by
// component).
inline void normal_at(const float* c, const float* l, const float* r, const float* u, const float* d, float* out) {
  const bool valid = (c[2] > 0) & (l[2] > 0) & (r[2] > 0) & (u[2] > 0) & (d[2] > 0);
  const float ax = d[0] - u[0], ay = d[1] - u[1], az = d[2] - u[2];  // dn - u
  const float bx = r[0] - l[0], by = r[1] - l[1], bz = r[2] - l[2];  // rv - lv
  const float nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
  const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
  const bool ok = valid & (len > 0);
  const float inv = 1.0f / len;
  out[0] = ok ? nx * inv : kInvalidNormal;
  out[1] = ok ? ny * inv : 0.0f;
  out[2] = ok ? nz * inv : 0.0f;
}

}  // namespace

KFUSION_SIMD_CLONES
void normal_row(const Float3* up_row, const Float3* row_in, const Float3* down_row, int W, Float3* out_normals) {
  const float* __restrict up = &up_row[0].x;
  const float* __restrict row = &row_in[0].x;
  const float* __restrict down = &down_row[0].x;
  float* __restrict out = &out_normals[0].x;
  if (W == 1) {
    normal_at(row, row, row, up, down, out);
    return;
  }
  normal_at(row, row, row + 3, up, down, out);  // x = 0: the left neighbour clamped to itself
  for (int x = 1; x < W - 1; ++x)
    normal_at(row + 3 * x, row + 3 * (x - 1), row + 3 * (x + 1), up + 3 * x, down + 3 * x, out + 3 * x);
  const int e = W - 1;
  normal_at(row + 3 * e, row + 3 * (e - 1), row + 3 * e, up + 3 * e, down + 3 * e, out + 3 * e);
}

}  // namespace slamperf::kfusion
