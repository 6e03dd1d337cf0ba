#include "icp_reduction.h"

#include "simd_clones.h"

#include <algorithm>
#include <cmath>

namespace slamperf::kfusion {

namespace {

// Pixels per pass: a whole row at 320x240 and its coarser levels. The chunk's values (27 KiB)
// stay in L1, and each of the 28 sums' calls and horizontal additions is paid once per row
// (64 pixels per pass: level-0 iterations 1.15x, level 2 1.35x the time).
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

struct Counts {
  int inliers = 0, too_far = 0, normal_mismatch = 0, other = 0;
};

// Pixels [0, n) of the chunk in three loops: the projection (vectorised), the reads of the
// reference pixels (scalar: GCC's generic tuning vectorises no gather, and a loop with one is
// not vectorised at all), then the checks and terms (vectorised). Branch-free: every pixel runs
// every test, a rejected pixel's terms are selected to 0. The arithmetic is vec3.h's transform,
// rotate, dot, cross and length, component by component (GCC vectorises no Float3 copies).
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
  for (int x = 0; x < n; ++x) {
    const Float3 rn = ref_normal[t.q[x]], rv = ref_vertex[t.q[x]];
    t.r[0][x] = rn.x;
    t.r[1][x] = rn.y;
    t.r[2][x] = rn.z;
    t.r[3][x] = rv.x;
    t.r[4][x] = rv.y;
    t.r[5][x] = rv.z;
  }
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

// sum over the chunk of a[i] * b[i], each product in double (exact: two floats' product fits).
KFUSION_SIMD_CLONES
double dot_double(const float* __restrict a, const float* __restrict b, int n) {
  double acc = 0;
#pragma omp simd reduction(+ : acc)
  for (int i = 0; i < n; ++i) acc += static_cast<double>(a[i]) * static_cast<double>(b[i]);
  return acc;
}

}  // namespace

// In chunks: the association pass, then each of the 28 sums of products over the chunk
// (pass 2). A rejected pixel's terms are 0, so it adds exactly 0; an inlier's products are the
// same as summed pixel by pixel, only the order of the additions differs (deterministic: it
// depends on the image size only).
void track_row(const Float3* vert, const Float3* norm, int W, const Float3* ref_vertex, const Float3* ref_normal,
               int refW, int refH, const Mat4f& pose, const Mat4f& view, double* s) {
  Terms t;
  for (int x0 = 0; x0 < W; x0 += kChunk) {
    const int n = std::min(kChunk, W - x0);
    const Counts c = associate(vert + x0, norm + x0, n, ref_vertex, ref_normal, refW, refH, pose, view, t);
    s[Reduction::kErrorSquared] += dot_double(t.e, t.e, n);
    int k = Reduction::kJtJ;
    for (int i = 0; i < 6; ++i) {
      s[Reduction::kJte + i] += dot_double(t.J[i], t.e, n);
      for (int j = i; j < 6; ++j) s[k++] += dot_double(t.J[i], t.J[j], n);
    }
    s[Reduction::kInliers] += c.inliers;
    s[Reduction::kTooFar] += c.too_far;
    s[Reduction::kNormalMismatch] += c.normal_mismatch;
    s[Reduction::kOtherRejects] += c.other;
  }
}

}  // namespace slamperf::kfusion
