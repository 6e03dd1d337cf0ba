#include "icp_reduction.h"

#include "simd_clones.h"

#include <algorithm>
#include <cmath>

namespace slamperf::kfusion {

namespace {

// Pixels per pass: a row at 320x240, two or four rows of its coarser levels. The chunk's values
// (27 KiB) stay in L1, and each pass's call and horizontal additions are paid once per 320
// pixels (shorter passes paid those per pass noticeably more often).
constexpr int kChunk = 320;

// A chunk's per-pixel values: the moved point and normal, the reference pixel read, then the
// error and Jacobian of each pixel (0 for a rejected one).
struct Terms {
  alignas(64) float p[3][kChunk];    // pose * vertex
  alignas(64) float m[3][kChunk];    // pose * normal (rotation)
  alignas(64) float r[6][kChunk];    // reference normal, then reference vertex
  alignas(64) int q[kChunk];         // reference pixel
  alignas(64) int in_image[kChunk];  // 0 or 1
  alignas(64) float e[kChunk];
  alignas(64) float J[6][kChunk];
};

// The reference pixels t.q[x] of the chunk's pixels [x0, x1) into t.r, one at a time.
inline void read_pixels(const Float3* __restrict ref_vertex, const Float3* __restrict ref_normal, int x0, int x1,
                        Terms& t) {
  for (int x = x0; x < x1; ++x) {
    const Float3 rn = ref_normal[t.q[x]], rv = ref_vertex[t.q[x]];
    t.r[0][x] = rn.x;
    t.r[1][x] = rn.y;
    t.r[2][x] = rn.z;
    t.r[3][x] = rv.x;
    t.r[4][x] = rv.y;
    t.r[5][x] = rv.z;
  }
}

constexpr int kRun = 16;  // pixels per test for a run of reference pixels

// The same for pixels [x, x + kRun) whose reference pixels are t.q[x], t.q[x] + 1, ...
inline void read_run(const Float3* __restrict ref_vertex, const Float3* __restrict ref_normal, int x, Terms& t) {
  const float* __restrict rn = &ref_normal[t.q[x]].x;
  const float* __restrict rv = &ref_vertex[t.q[x]].x;
  for (int i = 0; i < kRun; ++i) {
    t.r[0][x + i] = rn[3 * i];
    t.r[1][x + i] = rn[3 * i + 1];
    t.r[2][x + i] = rn[3 * i + 2];
    t.r[3][x + i] = rv[3 * i];
    t.r[4][x + i] = rv[3 * i + 1];
    t.r[5][x + i] = rv[3 * i + 2];
  }
}

struct Counts {
  int inliers = 0, too_far = 0, normal_mismatch = 0, other = 0;
};

// Pixels [0, n) of the chunk in three loops: the projection (vectorised), the reads of the
// reference pixels (runs, or scalar: GCC's generic tuning vectorises no gather, and a loop with
// one is not vectorised at all), then the checks and terms (vectorised). Branch-free: every
// pixel runs every test, a rejected pixel's terms are selected to 0. The arithmetic is vec3.h's
// transform, rotate, dot, cross and length, component by component (GCC vectorises no Float3
// copies).
KFUSION_SIMD_CLONES
Counts associate(const Float3* __restrict vert, const Float3* __restrict norm, int n,
                 const Float3* __restrict ref_vertex, const Float3* __restrict ref_normal, int refW, int refH,
                 const Mat4f& pose_in, const Mat4f& view_in, Terms& t) {
  const Mat4f P = pose_in, V = view_in;
  const float* m = P.m;
  const float* k = V.m;
  const float max_u = static_cast<float>(refW - 1), max_v = static_cast<float>(refH - 1);
  const float* __restrict vf = &vert[0].x;
  const float* __restrict nf = &norm[0].x;
#pragma omp simd
  for (int x = 0; x < n; ++x) {
    const float nx = nf[3 * x], ny = nf[3 * x + 1], nz = nf[3 * x + 2];
    const float vx = vf[3 * x], vy = vf[3 * x + 1], vz = vf[3 * x + 2];
    const float px = m[0] * vx + m[1] * vy + m[2] * vz + m[3];
    const float py = m[4] * vx + m[5] * vy + m[6] * vz + m[7];
    const float pz = m[8] * vx + m[9] * vy + m[10] * vz + m[11];
    const float qx = k[0] * px + k[1] * py + k[2] * pz + k[3];
    const float qy = k[4] * px + k[5] * py + k[6] * pz + k[7];
    const float qz = k[8] * px + k[9] * py + k[10] * pz + k[11];
    const float u = qx / qz, v = qy / qz;
    // Written so that NaN coordinates fail the check.
    const bool in_image = (nx != kInvalidNormal) & (qz > 0) & (u >= 0) & (u <= max_u) & (v >= 0) & (v <= max_v);
    // Outside the image the reference pixel (0, 0) is read, and does not count.
    const float cu = in_image ? u : 0.0f, cv = in_image ? v : 0.0f;
    t.q[x] = static_cast<int>(cv + 0.5f) * refW + static_cast<int>(cu + 0.5f);
    t.in_image[x] = in_image;
    t.p[0][x] = px;
    t.p[1][x] = py;
    t.p[2][x] = pz;
    t.m[0][x] = m[0] * nx + m[1] * ny + m[2] * nz;
    t.m[1][x] = m[4] * nx + m[5] * ny + m[6] * nz;
    t.m[2][x] = m[8] * nx + m[9] * ny + m[10] * nz;
  }
  // Under small motion 16 consecutive pixels mostly read 16 consecutive reference pixels
  // (at level 0; the coarse levels' step by 2 or 4, where runs of those gained nothing): their
  // float3 are then contiguous, read at fixed offsets (vector loads and shuffles) instead of
  // one pixel at a time.
  int x0 = 0;
  for (; x0 + kRun <= n; x0 += kRun) {
    bool run = true;
    for (int i = 1; i < kRun; ++i) run &= t.q[x0 + i] == t.q[x0] + i;
    if (run) read_run(ref_vertex, ref_normal, x0, t);
    else read_pixels(ref_vertex, ref_normal, x0, x0 + kRun, t);
  }
  read_pixels(ref_vertex, ref_normal, x0, n, t);
  int inliers = 0, too_far = 0, mismatch = 0, other = 0;
#pragma omp simd reduction(+ : inliers, too_far, mismatch, other)
  for (int x = 0; x < n; ++x) {
    const float px = t.p[0][x], py = t.p[1][x], pz = t.p[2][x];
    const float rx = t.r[0][x], ry = t.r[1][x], rz = t.r[2][x];
    const float dx = t.r[3][x] - px, dy = t.r[4][x] - py, dz = t.r[5][x] - pz;
    const bool associated = (t.in_image[x] != 0) & (rx != kInvalidNormal);
    const bool near = associated & (std::sqrt(dx * dx + dy * dy + dz * dz) <= kDistThreshold);
    const bool inlier = near & (t.m[0][x] * rx + t.m[1][x] * ry + t.m[2][x] * rz >= kNormalThreshold);
    t.e[x] = inlier ? rx * dx + ry * dy + rz * dz : 0.0f;
    t.J[0][x] = inlier ? rx : 0.0f;
    t.J[1][x] = inlier ? ry : 0.0f;
    t.J[2][x] = inlier ? rz : 0.0f;
    t.J[3][x] = inlier ? py * rz - pz * ry : 0.0f;
    t.J[4][x] = inlier ? pz * rx - px * rz : 0.0f;
    t.J[5][x] = inlier ? px * ry - py * rx : 0.0f;
    inliers += inlier;
    too_far += associated & !near;
    mismatch += near & !inlier;
    other += !associated;
  }
  return {inliers, too_far, mismatch, other};
}

// The 28 sums of products over the chunk, each product in double (exact: two floats' product
// fits), in two passes that each keep their sums in registers: e^2, J^T e and the first two rows
// of J^T J (18 sums of 7 terms), then the other four rows (10 sums of 4 terms). A sum per call
// read two arrays, converted both and added one product per element: 28 passes over the chunk.
// Each sum adds the same products in the same lanes and the same order as such a call did.
KFUSION_SIMD_CLONES
void add_products_rows01(const Terms& t, int n, double* s) {
  const float *__restrict e = t.e, *__restrict j0 = t.J[0], *__restrict j1 = t.J[1], *__restrict j2 = t.J[2],
              *__restrict j3 = t.J[3], *__restrict j4 = t.J[4], *__restrict j5 = t.J[5];
  double ee = 0, e0 = 0, e1 = 0, e2 = 0, e3 = 0, e4 = 0, e5 = 0;
  double a00 = 0, a01 = 0, a02 = 0, a03 = 0, a04 = 0, a05 = 0, a11 = 0, a12 = 0, a13 = 0, a14 = 0, a15 = 0;
#pragma omp simd reduction(+ : ee, e0, e1, e2, e3, e4, e5, a00, a01, a02, a03, a04, a05, a11, a12, a13, a14, a15)
  for (int i = 0; i < n; ++i) {
    const double de = e[i], d0 = j0[i], d1 = j1[i], d2 = j2[i], d3 = j3[i], d4 = j4[i], d5 = j5[i];
    ee += de * de;
    e0 += d0 * de;
    e1 += d1 * de;
    e2 += d2 * de;
    e3 += d3 * de;
    e4 += d4 * de;
    e5 += d5 * de;
    a00 += d0 * d0;
    a01 += d0 * d1;
    a02 += d0 * d2;
    a03 += d0 * d3;
    a04 += d0 * d4;
    a05 += d0 * d5;
    a11 += d1 * d1;
    a12 += d1 * d2;
    a13 += d1 * d3;
    a14 += d1 * d4;
    a15 += d1 * d5;
  }
  const double v[18] = {ee, e0, e1, e2, e3, e4, e5, a00, a01, a02, a03, a04, a05, a11, a12, a13, a14, a15};
  for (int i = 0; i < 18; ++i) s[i] += v[i];  // Reduction's layout: e^2, J^T e, then J^T J row by row
}

KFUSION_SIMD_CLONES
void add_products_rows2345(const Terms& t, int n, double* s) {
  const float *__restrict j2 = t.J[2], *__restrict j3 = t.J[3], *__restrict j4 = t.J[4], *__restrict j5 = t.J[5];
  double a22 = 0, a23 = 0, a24 = 0, a25 = 0, a33 = 0, a34 = 0, a35 = 0, a44 = 0, a45 = 0, a55 = 0;
#pragma omp simd reduction(+ : a22, a23, a24, a25, a33, a34, a35, a44, a45, a55)
  for (int i = 0; i < n; ++i) {
    const double d2 = j2[i], d3 = j3[i], d4 = j4[i], d5 = j5[i];
    a22 += d2 * d2;
    a23 += d2 * d3;
    a24 += d2 * d4;
    a25 += d2 * d5;
    a33 += d3 * d3;
    a34 += d3 * d4;
    a35 += d3 * d5;
    a44 += d4 * d4;
    a45 += d4 * d5;
    a55 += d5 * d5;
  }
  const double v[10] = {a22, a23, a24, a25, a33, a34, a35, a44, a45, a55};
  for (int i = 0; i < 10; ++i) s[i] += v[i];
}

// Requests the cache lines of the float3 [p, p + n). The maps (1.8 MiB each at level 0, more
// than the L2) come from L3 at every iteration, and a chunk's pixels are read in three short
// loops, too short for the hardware prefetchers to run ahead of them.
inline void prefetch_float3(const Float3* p, int n) {
  const char* c = reinterpret_cast<const char*>(p);
  for (int b = 0; b < n * static_cast<int>(sizeof(Float3)); b += 64) __builtin_prefetch(c + b);
}

}  // namespace

// In chunks: the association pass, then the 28 sums of products over the chunk. A rejected
// pixel's terms are 0, so it adds exactly 0; an inlier's products are the same as summed pixel
// by pixel, only the order of the additions differs (deterministic: it depends on n only).
void track_pixels(const Float3* vert, const Float3* norm, int n, const Float3* ref_vertex, const Float3* ref_normal,
                  int refW, int refH, const Mat4f& pose, const Mat4f& view, double* s) {
  Terms t;
  for (int x0 = 0; x0 < n; x0 += kChunk) {
    const int m = std::min(kChunk, n - x0);
    const int next = std::min(kChunk, n - x0 - m);  // the next chunk's pixels, requested while this one runs
    if (next > 0) {
      prefetch_float3(vert + x0 + m, next);
      prefetch_float3(norm + x0 + m, next);
    }
    const Counts c = associate(vert + x0, norm + x0, m, ref_vertex, ref_normal, refW, refH, pose, view, t);
    // Where this chunk's reference pixels ran on with its pixels (level 0 under small motion),
    // the next chunk's most likely follow them. (At the coarse levels they step by 2 or 4, rows
    // apart: no guess is made there.)
    if (next > 0 && t.in_image[0] && t.in_image[m - 1] && std::abs(t.q[m - 1] - t.q[0] - (m - 1)) < m / 4) {
      const int q = t.q[m - 1] + 1, k = std::min(next, refW * refH - q);
      if (k > 0) {
        prefetch_float3(ref_vertex + q, k);
        prefetch_float3(ref_normal + q, k);
      }
    }
    add_products_rows01(t, m, s);                        // sums 0..17
    add_products_rows2345(t, m, s + Reduction::kJtJ + 11);  // sums 18..27: J^T J rows 2..5
    s[Reduction::kInliers] += c.inliers;
    s[Reduction::kTooFar] += c.too_far;
    s[Reduction::kNormalMismatch] += c.normal_mismatch;
    s[Reduction::kOtherRejects] += c.other;
  }
}

}  // namespace slamperf::kfusion
