// kfusion-cpp's raycast for 16 pixels in AVX-512 lanes: the rays' set-up, march_ray() of
// tsdf_sampling.h and the vertex/normal written out, operation for operation the one-ray code
// of CpuBackend::raycast, with masks where it branches; four packets of a row march together, a
// step of each in turn. (Set-up and write-out in scalar code were a quarter of the raycast:
// three divisions and two square roots per pixel.) Built without fused multiply-adds (like the
// scalar code), with the target attribute on the functions only, so nothing else here can pick
// up AVX-512 instructions; called only where the CPU has them.
#include "raycast_packets.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace slamperf::kfusion {

#if defined(__x86_64__)

// GCC 12's own avx512fintrin.h initialises its "undefined" vectors from themselves, which
// -W(maybe-)uninitialized reports once the intrinsics are inlined here (a header false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace {

// The rays of a packet: origin (shared), unit directions, their reciprocals (the ray-box test's,
// which the superblock exits use again) and [tnear, tfar) per lane; a lane with tnear >= tfar
// (no intersection with the volume, or past the row's end) gives -1 unmarched.
struct RayPacket {
  Float3 origin;
  alignas(64) float dx[16], dy[16], dz[16];
  alignas(64) float inv_d[3][16];
  alignas(64) float tnear[16], tfar[16];
};

// Per lane: the distance to the surface, or -1; where it hit, gradient() at the hit point
// origin + dir * t (the normal before normalising), elsewhere nothing is written.
struct PacketHits {
  alignas(64) float t[16];
  alignas(64) float gx[16], gy[16], gz[16];
};

#define KFUSION_AVX512 __attribute__((target("avx512f"), always_inline)) inline

struct Axis16 {
  __m512i i0, i1;
  __m512 f;
  // For the x axis, read in pairs: the voxel pair (pair, pair + 1) holds i0 and i1 (they are
  // either consecutive, or equal where clamped at a face), and `odd0`/`odd1` say which of the
  // pair's two each is.
  __m512i pair;
  __mmask16 odd0, odd1;
};

// Axis of tsdf_sampling.h: s = pos * scale - 0.5, b = floor(s), f = s - b, clamped indices.
KFUSION_AVX512 Axis16 axis16(__m512 pos, float scale, int res) {
  const __m512 s = _mm512_sub_ps(_mm512_mul_ps(pos, _mm512_set1_ps(scale)), _mm512_set1_ps(0.5f));
  const __m512 b = _mm512_roundscale_ps(s, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  const __m512i bi = _mm512_cvttps_epi32(b);
  const __m512i lo = _mm512_setzero_si512(), hi = _mm512_set1_epi32(res - 1);
  const __m512i i0 = _mm512_min_epi32(_mm512_max_epi32(bi, lo), hi);
  const __m512i i1 = _mm512_min_epi32(_mm512_max_epi32(_mm512_add_epi32(bi, _mm512_set1_epi32(1)), lo), hi);
  const __m512i pair = _mm512_min_epi32(i0, _mm512_set1_epi32(res - 2));
  return {i0, i1, _mm512_sub_ps(s, b), pair, _mm512_cmpneq_epi32_mask(i0, pair), _mm512_cmpneq_epi32_mask(i1, pair)};
}

// x + nx * (y + ny * z): the index of (x, y, z) in a grid with nx by ny cells per slice (the
// volume, the blocks, the superblocks).
KFUSION_AVX512 __m512i linear16(__m512i x, __m512i y, __m512i z, int nx, int ny) {
  return _mm512_add_epi32(
      x, _mm512_mullo_epi32(_mm512_set1_epi32(nx), _mm512_add_epi32(y, _mm512_mullo_epi32(_mm512_set1_epi32(ny), z))));
}

// The tsdf plane's entries (tsdf_plane.h) of voxels (x, y, z) for the lanes in `m`, in the low
// halves of 32-bit reads at their offsets (the high halves: the next voxels'), 0 elsewhere.
KFUSION_AVX512 __m512i tsdf_words16(const VolumeView& v, __mmask16 m, __m512i x, __m512i y, __m512i z) {
  return _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), m, linear16(x, y, z, v.res[0], v.res[1]), v.tsdf, 2);
}

// vox(): a tsdf (sign-extended into a 32-bit lane) as a float.
KFUSION_AVX512 __m512 tsdf16(__m512i tsdf) {
  return _mm512_mul_ps(_mm512_cvtepi32_ps(tsdf), _mm512_set1_ps(1.0f / kTsdfScale));
}

// vox() at (x.i0, y, z) and (x.i1, y, z) for the lanes in `m` (0 elsewhere): the pair
// (x.pair, x.pair + 1) as one 32-bit element of the tsdf plane per lane.
KFUSION_AVX512 void vox_pair16(const VolumeView& v, __mmask16 m, const Axis16& x, __m512i y, __m512i z, __m512& c0,
                               __m512& c1) {
  const __m512i w = tsdf_words16(v, m, x.pair, y, z);
  const __m512i first = _mm512_srai_epi32(_mm512_slli_epi32(w, 16), 16), second = _mm512_srai_epi32(w, 16);
  c0 = tsdf16(_mm512_mask_mov_epi32(first, x.odd0, second));
  c1 = tsdf16(_mm512_mask_mov_epi32(first, x.odd1, second));
}

// origin + dir * t
KFUSION_AVX512 void position(__m512 ox, __m512 oy, __m512 oz, __m512 dx, __m512 dy, __m512 dz, __m512 t, __m512& px,
                             __m512& py, __m512& pz) {
  px = _mm512_add_ps(ox, _mm512_mul_ps(dx, t));
  py = _mm512_add_ps(oy, _mm512_mul_ps(dy, t));
  pz = _mm512_add_ps(oz, _mm512_mul_ps(dz, t));
}

KFUSION_AVX512 __m512 lerp(__m512 a, __m512 b, __m512 f) {  // a * (1 - f) + b * f
  return _mm512_add_ps(_mm512_mul_ps(a, _mm512_sub_ps(_mm512_set1_ps(1.0f), f)), _mm512_mul_ps(b, f));
}

// trilinear() of tsdf_sampling.h's arithmetic, same order of operations, on given corners: cAB
// is the pair along x at (y.iA, z.iB).
KFUSION_AVX512 __m512 trilinear_of(const __m512 (&c00)[2], const __m512 (&c10)[2], const __m512 (&c01)[2],
                                   const __m512 (&c11)[2], __m512 fx, __m512 fy, __m512 fz) {
  return lerp(lerp(lerp(c00[0], c00[1], fx), lerp(c10[0], c10[1], fx), fy),
              lerp(lerp(c01[0], c01[1], fx), lerp(c11[0], c11[1], fx), fy), fz);
}

// trilinear() of tsdf_sampling.h: the four pairs read, then trilinear_of().
KFUSION_AVX512 __m512 trilinear16(const VolumeView& v, __mmask16 m, const Axis16& x, const Axis16& y, const Axis16& z) {
  __m512 c00[2], c10[2], c01[2], c11[2];
  vox_pair16(v, m, x, y.i0, z.i0, c00[0], c00[1]);
  vox_pair16(v, m, x, y.i1, z.i0, c10[0], c10[1]);
  vox_pair16(v, m, x, y.i0, z.i1, c01[0], c01[1]);
  vox_pair16(v, m, x, y.i1, z.i1, c11[0], c11[1]);
  return trilinear_of(c00, c10, c01, c11, x.f, y.f, z.f);
}

// interp()
KFUSION_AVX512 __m512 interp16(const VolumeView& v, __mmask16 m, __m512 px, __m512 py, __m512 pz) {
  return trilinear16(v, m, axis16(px, v.scale[0], v.res[0]), axis16(py, v.scale[1], v.res[1]),
                     axis16(pz, v.scale[2], v.res[2]));
}

// The four plane entries q .. q + 3 (q = x - 1) of voxel rows (y, z), for the lanes in `m`, as
// tsdf floats: two 8-lane 64-bit gathers, split into the entries' 16-lane vectors.
KFUSION_AVX512 void quad16(const VolumeView& v, __mmask16 m, __m512i q, __m512i y, __m512i z, __m512 (&out)[4]) {
  const __m512i idx = linear16(q, y, z, v.res[0], v.res[1]);
  const __m512i lo = _mm512_mask_i32gather_epi64(_mm512_setzero_si512(), static_cast<__mmask8>(m),
                                                 _mm512_castsi512_si256(idx), v.tsdf, 2);
  const __m512i hi = _mm512_mask_i32gather_epi64(_mm512_setzero_si512(), static_cast<__mmask8>(m >> 8),
                                                 _mm512_extracti64x4_epi64(idx, 1), v.tsdf, 2);
  // Per lane, dword 2k holds entries q, q + 1 and dword 2k + 1 entries q + 2, q + 3.
  const __m512i even = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
  const __m512i w01 = _mm512_permutex2var_epi32(lo, even, hi);
  const __m512i w23 = _mm512_permutex2var_epi32(lo, _mm512_add_epi32(even, _mm512_set1_epi32(1)), hi);
  out[0] = tsdf16(_mm512_srai_epi32(_mm512_slli_epi32(w01, 16), 16));
  out[1] = tsdf16(_mm512_srai_epi32(w01, 16));
  out[2] = tsdf16(_mm512_srai_epi32(_mm512_slli_epi32(w23, 16), 16));
  out[3] = tsdf16(_mm512_srai_epi32(w23, 16));
}

// Whether, along an axis, the samples at pos -+ one voxel (`m`, `p`) take the indices just below
// and above pos's (`c`), with none of the three clamped: i0 - 1, i0 | i0, i0 + 1 | i0 + 1, i0 + 2.
KFUSION_AVX512 __mmask16 neighbours16(const Axis16& m, const Axis16& c, const Axis16& p) {
  const __m512i one = _mm512_set1_epi32(1), two = _mm512_set1_epi32(2);
  return _mm512_cmpeq_epi32_mask(m.i0, _mm512_sub_epi32(c.i0, one)) & _mm512_cmpeq_epi32_mask(m.i1, c.i0) &
         _mm512_cmpeq_epi32_mask(c.i1, _mm512_add_epi32(c.i0, one)) &
         _mm512_cmpeq_epi32_mask(p.i0, _mm512_add_epi32(c.i0, one)) &
         _mm512_cmpeq_epi32_mask(p.i1, _mm512_add_epi32(c.i0, two));
}

// gradient(): the six samples one voxel apart, sharing the other two axes. Where every lane's
// samples take the voxels next to pos's (neighbours16: all but rays near a face), the 48 voxel
// reads overlap in 32 voxels: the x samples' four 4-voxel runs along x (their middle pairs are
// what the y and z samples read at pos's own rows), and the y and z samples' outer rows, 12
// gathers instead of 24, the same values, so the same sums.
KFUSION_AVX512 void gradient16(const VolumeView& v, __mmask16 m, __m512 px, __m512 py, __m512 pz, float* gx,
                               float* gy, float* gz) {
  const __m512 hx = _mm512_set1_ps(v.voxel[0]), hy = _mm512_set1_ps(v.voxel[1]), hz = _mm512_set1_ps(v.voxel[2]);
  const Axis16 x = axis16(px, v.scale[0], v.res[0]), y = axis16(py, v.scale[1], v.res[1]),
               z = axis16(pz, v.scale[2], v.res[2]);
  const Axis16 xp = axis16(_mm512_add_ps(px, hx), v.scale[0], v.res[0]),
               xm = axis16(_mm512_sub_ps(px, hx), v.scale[0], v.res[0]);
  const Axis16 yp = axis16(_mm512_add_ps(py, hy), v.scale[1], v.res[1]),
               ym = axis16(_mm512_sub_ps(py, hy), v.scale[1], v.res[1]);
  const Axis16 zp = axis16(_mm512_add_ps(pz, hz), v.scale[2], v.res[2]),
               zm = axis16(_mm512_sub_ps(pz, hz), v.scale[2], v.res[2]);
  const __mmask16 inner = neighbours16(xm, x, xp) & neighbours16(ym, y, yp) & neighbours16(zm, z, zp);
  if ((m & inner) != m) {
    _mm512_storeu_ps(gx, _mm512_sub_ps(trilinear16(v, m, xp, y, z), trilinear16(v, m, xm, y, z)));
    _mm512_storeu_ps(gy, _mm512_sub_ps(trilinear16(v, m, x, yp, z), trilinear16(v, m, x, ym, z)));
    _mm512_storeu_ps(gz, _mm512_sub_ps(trilinear16(v, m, x, y, zp), trilinear16(v, m, x, y, zm)));
    return;
  }
  // q[a][b]: voxels x.i0 - 1 .. x.i0 + 2 of row (y.i0 + a, z.i0 + b).
  const __m512i q0 = _mm512_sub_epi32(x.i0, _mm512_set1_epi32(1));
  __m512 q[2][2][4];
  quad16(v, m, q0, y.i0, z.i0, q[0][0]);
  quad16(v, m, q0, y.i1, z.i0, q[1][0]);
  quad16(v, m, q0, y.i0, z.i1, q[0][1]);
  quad16(v, m, q0, y.i1, z.i1, q[1][1]);
  // Pairs along x at pos's x: entries 1, 2 of a run; at x -+ 1: entries 0, 1 and 2, 3.
  const __m512 xm00[2] = {q[0][0][0], q[0][0][1]}, xm10[2] = {q[1][0][0], q[1][0][1]},
               xm01[2] = {q[0][1][0], q[0][1][1]}, xm11[2] = {q[1][1][0], q[1][1][1]};
  const __m512 xp00[2] = {q[0][0][2], q[0][0][3]}, xp10[2] = {q[1][0][2], q[1][0][3]},
               xp01[2] = {q[0][1][2], q[0][1][3]}, xp11[2] = {q[1][1][2], q[1][1][3]};
  const __m512 c00[2] = {q[0][0][1], q[0][0][2]}, c10[2] = {q[1][0][1], q[1][0][2]},
               c01[2] = {q[0][1][1], q[0][1][2]}, c11[2] = {q[1][1][1], q[1][1][2]};
  _mm512_storeu_ps(gx, _mm512_sub_ps(trilinear_of(xp00, xp10, xp01, xp11, xp.f, y.f, z.f),
                                     trilinear_of(xm00, xm10, xm01, xm11, xm.f, y.f, z.f)));
  // The outer rows: y.i0 - 1 and y.i0 + 2 (at z.i0, z.i1), z.i0 - 1 and z.i0 + 2 (at y.i0, y.i1).
  __m512 ylo0[2], ylo1[2], yhi0[2], yhi1[2], zlo0[2], zlo1[2], zhi0[2], zhi1[2];
  vox_pair16(v, m, x, ym.i0, z.i0, ylo0[0], ylo0[1]);
  vox_pair16(v, m, x, ym.i0, z.i1, ylo1[0], ylo1[1]);
  vox_pair16(v, m, x, yp.i1, z.i0, yhi0[0], yhi0[1]);
  vox_pair16(v, m, x, yp.i1, z.i1, yhi1[0], yhi1[1]);
  vox_pair16(v, m, x, y.i0, zm.i0, zlo0[0], zlo0[1]);
  vox_pair16(v, m, x, y.i1, zm.i0, zlo1[0], zlo1[1]);
  vox_pair16(v, m, x, y.i0, zp.i1, zhi0[0], zhi0[1]);
  vox_pair16(v, m, x, y.i1, zp.i1, zhi1[0], zhi1[1]);
  // y + 1: rows yp.i0 = y.i1, yp.i1 = y.i0 + 2; y - 1: rows ym.i0 = y.i0 - 1, ym.i1 = y.i0.
  _mm512_storeu_ps(gy, _mm512_sub_ps(trilinear_of(c10, yhi0, c11, yhi1, x.f, yp.f, z.f),
                                     trilinear_of(ylo0, c00, ylo1, c01, x.f, ym.f, z.f)));
  // z + 1: planes zp.i0 = z.i1, zp.i1 = z.i0 + 2; z - 1: planes zm.i0 = z.i0 - 1, zm.i1 = z.i0.
  _mm512_storeu_ps(gz, _mm512_sub_ps(trilinear_of(c01, c11, zhi0, zhi1, x.f, y.f, zp.f),
                                     trilinear_of(zlo0, zlo1, c00, c10, x.f, y.f, zm.f)));
}

// A byte of the occupancy map per lane in `m` (0 elsewhere): a 32-bit gather at byte offsets,
// masked to its low byte (the map ends in kTailBytes for that, tsdf_blocks.h).
KFUSION_AVX512 __m512i bytes16(const uint8_t* base, __mmask16 m, __m512i idx) {
  const __m512i w = _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), m, idx, base, 1);
  return _mm512_and_si512(w, _mm512_set1_epi32(0xff));
}

// What every packet of a row shares in the march: the rays' origin, the two step lengths and
// the volume's bounds and scales, as vectors.
struct MarchShared {
  __m512 ox, oy, oz, large, fine, sx, sy, sz, vs[3], oa[3];
  __m512i rx, ry, rz;
  float margin;
  const uint8_t* reach;  // without it every block counts as occupied
  KFUSION_AVX512 MarchShared(const VolumeView& v, Float3 origin, float step, float largestep) {
    ox = _mm512_set1_ps(origin.x);
    oy = _mm512_set1_ps(origin.y);
    oz = _mm512_set1_ps(origin.z);
    large = _mm512_set1_ps(largestep);
    fine = _mm512_set1_ps(step);
    sx = _mm512_set1_ps(v.scale[0]);
    sy = _mm512_set1_ps(v.scale[1]);
    sz = _mm512_set1_ps(v.scale[2]);
    const float o3[3] = {origin.x, origin.y, origin.z};
    for (int a = 0; a < 3; ++a) {
      vs[a] = _mm512_set1_ps(v.voxel[a]);
      oa[a] = _mm512_set1_ps(o3[a]);
    }
    rx = _mm512_set1_epi32(v.res[0] - 1);
    ry = _mm512_set1_epi32(v.res[1] - 1);
    rz = _mm512_set1_epi32(v.res[2] - 1);
    margin = 0.01f * std::min({v.voxel[0], v.voxel[1], v.voxel[2]});
    reach = v.reach;
  }
};

// One packet's march (march_ray() in lanes) as a state that advance() moves one step: the
// march is a chain of dependent reads (each step's position comes from the last step's
// samples), so one packet at a time leaves the core waiting on each gather; march_packets()
// advances several packets in turn, whose chains are independent.
struct PacketMarch {
  __m512 dx, dy, dz, tfar;
  // For the exits from empty space, per axis: 1 / d, whether the ray moves along the axis at
  // all, and whether up it.
  __m512 inv_d[3];
  __mmask16 moves[3], up[3];
  __m512 t, result, f_t, stepsize, t_prev;
  __mmask16 active;
  __mmask16 exact;  // f_t was read at t_prev

  KFUSION_AVX512 void start(const VolumeView& v, const MarchShared& s, const RayPacket& r) {
    const __m512 zero = _mm512_setzero_ps();
    dx = _mm512_load_ps(r.dx);
    dy = _mm512_load_ps(r.dy);
    dz = _mm512_load_ps(r.dz);
    tfar = _mm512_load_ps(r.tfar);
    const __m512 d3[3] = {dx, dy, dz};
    for (int a = 0; a < 3; ++a) {
      inv_d[a] = _mm512_load_ps(r.inv_d[a]);
      up[a] = _mm512_cmp_ps_mask(d3[a], zero, _CMP_GT_OQ);
      moves[a] = up[a] | _mm512_cmp_ps_mask(d3[a], zero, _CMP_LT_OQ);
    }
    t = _mm512_load_ps(r.tnear);
    result = _mm512_set1_ps(-1.0f);
    active = _mm512_cmp_ps_mask(t, tfar, _CMP_LT_OQ);
    __m512 px, py, pz;
    position(s.ox, s.oy, s.oz, dx, dy, dz, t, px, py, pz);
    f_t = interp16(v, active, px, py, pz);
    active &= _mm512_cmp_ps_mask(f_t, zero, _CMP_GT_OQ);  // !(f_t > 0): -1
    stepsize = s.large;
    t_prev = t;
    exact = 0xffff;
    t = _mm512_mask_add_ps(t, active, t, stepsize);
    active &= _mm512_cmp_ps_mask(t, tfar, _CMP_LT_OQ);
  }

  // One step of the lanes still marching (active, which must not be 0).
  KFUSION_AVX512 void advance(const VolumeView& v, const MarchShared& s) {
    const __m512 ox = s.ox, oy = s.oy, oz = s.oz, large = s.large, fine = s.fine, sx = s.sx, sy = s.sy, sz = s.sz;
    const __m512 zero = _mm512_setzero_ps();
    const __m512i lo = _mm512_setzero_si512(), rx = s.rx, ry = s.ry, rz = s.rz;
    const __m512 *vs = s.vs, *oa = s.oa;
    const float margin = s.margin;
    const uint8_t* reach = s.reach;
    __m512 px, py, pz;
    position(ox, oy, oz, dx, dy, dz, t, px, py, pz);
    const __mmask16 coarse = active & _mm512_cmp_ps_mask(stepsize, large, _CMP_EQ_OQ);
    __mmask16 empty = 0;
    if (coarse) {
      // nearest_voxel()
      const __m512i ix = _mm512_min_epi32(_mm512_max_epi32(_mm512_cvttps_epi32(_mm512_mul_ps(px, sx)), lo), rx);
      const __m512i iy = _mm512_min_epi32(_mm512_max_epi32(_mm512_cvttps_epi32(_mm512_mul_ps(py, sy)), lo), ry);
      const __m512i iz = _mm512_min_epi32(_mm512_max_epi32(_mm512_cvttps_epi32(_mm512_mul_ps(pz, sz)), lo), rz);
      // In an empty block (reach r >= 1, block_reach.h): the sample is empty, and so are the
      // following ones up to the far face of the empty cube of blocks b - (r - 1) .. b + (r - 1)
      // around it: the same steps, nothing read.
      __mmask16 in_empty = 0;
      if (reach) {
        const __m512i ib[3] = {_mm512_srai_epi32(ix, kBlockShift), _mm512_srai_epi32(iy, kBlockShift),
                               _mm512_srai_epi32(iz, kBlockShift)};
        const __m512i rb = bytes16(reach, coarse, linear16(ib[0], ib[1], ib[2], v.blocks[0], v.blocks[1]));
        in_empty = _mm512_mask_cmpneq_epi32_mask(coarse, rb, lo);
        if (in_empty) {
          // The exit is taken with 1 / d (once per packet) instead of divisions per step: it may
          // differ from the exact one by an ulp or so, far inside its margin, and where within
          // the margin the skip stops does not change the march (the samples it skips are
          // empty either way, and the next one is checked).
          __m512 t_exit = _mm512_set1_ps(INFINITY);
          const __m512i r1 = _mm512_sub_epi32(rb, _mm512_set1_epi32(1));
          for (int a = 0; a < 3; ++a) {
            // The face the ray leaves by: block b + r's lower face going up the axis, block
            // b - (r - 1)'s lower face going down.
            const __m512i face = _mm512_mask_blend_epi32(up[a], _mm512_sub_epi32(ib[a], r1), _mm512_add_epi32(ib[a], rb));
            const __m512 c = _mm512_mul_ps(
                _mm512_sub_ps(_mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_slli_epi32(face, kBlockShift)), vs[a]), oa[a]),
                inv_d[a]);
            t_exit = _mm512_mask_min_ps(t_exit, moves[a], c, t_exit);  // std::min(t, c)
          }
          const __m512 limit = _mm512_min_ps(_mm512_sub_ps(t_exit, _mm512_set1_ps(margin)), tfar);
          // The same steps, eight to a test of the mask: a lane whose next step would pass
          // the limit stays where it is (t only grows, so it would pass at every later one).
          for (__mmask16 m = in_empty; m;) {
            __m512 tn = t;
#pragma GCC unroll 8
            for (int k = 0; k < 8; ++k) {
              tn = _mm512_add_ps(tn, stepsize);
              m &= _mm512_cmp_ps_mask(tn, limit, _CMP_LT_OQ);
              t = _mm512_mask_mov_ps(t, m, tn);
            }
          }
        }
      }
      // voxel_is_empty() for the others (in occupied blocks): the voxel's value.
      const __mmask16 read = coarse & ~in_empty;
      __mmask16 empty_value = 0;
      if (read) {
        const __m512i w = tsdf_words16(v, read, ix, iy, iz);
        empty_value = _mm512_mask_cmpeq_epi32_mask(read, _mm512_and_si512(w, _mm512_set1_epi32(0xffff)),
                                                   _mm512_set1_epi32(static_cast<int>(kTsdfScale)));
      }
      empty = in_empty | empty_value;
      t_prev = _mm512_mask_mov_ps(t_prev, empty, t);
      exact &= ~empty;
    }
    const __mmask16 need = active & ~empty;
    if (need) {
      const __m512 f_tt = interp16(v, need, px, py, pz);
      const __mmask16 crossed = need & _mm512_cmp_ps_mask(f_tt, zero, _CMP_LT_OQ);
      const __mmask16 hit = crossed & exact;
      // t + stepsize * f_tt / (f_t - f_tt)
      result = _mm512_mask_mov_ps(
          result, hit, _mm512_add_ps(t, _mm512_div_ps(_mm512_mul_ps(stepsize, f_tt), _mm512_sub_ps(f_t, f_tt))));
      active &= ~hit;
      const __mmask16 backup = crossed & ~exact;  // overshot past skipped samples: resume finely
      if (backup) {
        t = _mm512_mask_mov_ps(t, backup, t_prev);
        __m512 qx, qy, qz;
        position(ox, oy, oz, dx, dy, dz, t, qx, qy, qz);
        const __m512 fb = interp16(v, backup, qx, qy, qz);
        const __mmask16 resume = backup & _mm512_cmp_ps_mask(fb, zero, _CMP_GT_OQ);
        const __mmask16 stop = backup & ~resume;  // !(f_t > 0): the distance is t
        result = _mm512_mask_mov_ps(result, stop, t);
        active &= ~stop;
        f_t = _mm512_mask_mov_ps(f_t, resume, fb);
        exact |= resume;
        stepsize = _mm512_mask_mov_ps(stepsize, resume, fine);
      }
      const __mmask16 ahead = need & ~crossed;
      const __mmask16 near = _mm512_cmp_ps_mask(f_tt, _mm512_set1_ps(0.8f), _CMP_LT_OQ);
      stepsize = _mm512_mask_mov_ps(stepsize, ahead, _mm512_mask_mov_ps(large, near, fine));
      f_t = _mm512_mask_mov_ps(f_t, ahead, f_tt);
      t_prev = _mm512_mask_mov_ps(t_prev, ahead, t);
      exact |= ahead;
    }
    t = _mm512_mask_add_ps(t, active, t, stepsize);
    active &= _mm512_cmp_ps_mask(t, tfar, _CMP_LT_OQ);
  }

  // The distances (-1: no hit) into out.t, and the normals' gradients at the hits (origin +
  // dir * t, as the scalar code computes the hit).
  KFUSION_AVX512 void finish(const VolumeView& v, const MarchShared& s, PacketHits& out) const {
    _mm512_storeu_ps(out.t, result);
    const __mmask16 found = _mm512_cmp_ps_mask(result, _mm512_setzero_ps(), _CMP_GT_OQ);
    if (found) {
      __m512 px, py, pz;
      position(s.ox, s.oy, s.oz, dx, dy, dz, result, px, py, pz);
      gradient16(v, found, px, py, pz, out.gx, out.gy, out.gz);
    }
  }
};

// The marches of N packets, a step of each in turn while any lane of any is marching (a
// finished packet's turn is skipped): each packet takes exactly its own steps, so the results
// are those of marching the packets one after another.
template <int N>
KFUSION_AVX512 void march_packets(const VolumeView& v, const MarchShared& s, const RayPacket* rays, PacketHits* out) {
  PacketMarch m[N];
  for (int i = 0; i < N; ++i) m[i].start(v, s, rays[i]);
  for (;;) {
    __mmask16 any = 0;
    for (int i = 0; i < N; ++i) any |= m[i].active;
    if (!any) break;
    for (int i = 0; i < N; ++i)
      if (m[i].active) m[i].advance(v, s);
  }
  for (int i = 0; i < N; ++i) m[i].finish(v, s, out[i]);
}

// std::fmin / std::fmax (glibc's, as the one-ray set-up calls them): vminps / vmaxps give their
// second operand where either is NaN, fmin / fmax the other operand where one is NaN.
KFUSION_AVX512 __m512 fmin16(__m512 a, __m512 b) {
  return _mm512_mask_mov_ps(_mm512_min_ps(a, b), _mm512_cmp_ps_mask(b, b, _CMP_UNORD_Q), a);
}
KFUSION_AVX512 __m512 fmax16(__m512 a, __m512 b) {
  return _mm512_mask_mov_ps(_mm512_max_ps(a, b), _mm512_cmp_ps_mask(b, b, _CMP_UNORD_Q), a);
}

// CpuBackend::raycast's ray() for pixels (x0 + lane, y), operation for operation: the unit
// direction through the pixel and its [tnear, tfar) inside the volume and the near/far planes.
// Lanes at x >= width get no ray.
KFUSION_AVX512 void rays16(const VolumeView& v, const RaycastCamera& c, int x0, int y, RayPacket& r) {
  const float* m = c.pose.m;
  const __m512 lane = _mm512_setr_ps(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512 px = _mm512_add_ps(_mm512_set1_ps(static_cast<float>(x0)), lane);  // exact: x < 2^24
  const __m512 ux = _mm512_div_ps(_mm512_sub_ps(px, _mm512_set1_ps(c.k.cx)), _mm512_set1_ps(c.k.fx));
  const __m512 uy = _mm512_set1_ps((static_cast<float>(y) - c.k.cy) / c.k.fy);
  // rotate(pose, (ux, uy, 1)): the third products are m[2] * 1 etc., exactly m[2].
  __m512 d[3];
  for (int a = 0; a < 3; ++a)
    d[a] = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(_mm512_set1_ps(m[4 * a]), ux), _mm512_mul_ps(_mm512_set1_ps(m[4 * a + 1]), uy)),
                         _mm512_set1_ps(m[4 * a + 2]));
  // normalize(): a * (1 / length(a))
  const __m512 len = _mm512_sqrt_ps(
      _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(d[0], d[0]), _mm512_mul_ps(d[1], d[1])), _mm512_mul_ps(d[2], d[2])));
  const __m512 one = _mm512_set1_ps(1.0f), inv_len = _mm512_div_ps(one, len);
  __m512 tmin = _mm512_set1_ps(kNearPlane), tmax = _mm512_set1_ps(kFarPlane);
  for (int a = 0; a < 3; ++a) {
    d[a] = _mm512_mul_ps(d[a], inv_len);
    const __m512 o = _mm512_set1_ps(m[4 * a + 3]);
    const __m512 inv = _mm512_div_ps(one, d[a]);
    _mm512_store_ps(r.inv_d[a], inv);
    const __m512 t0 = _mm512_mul_ps(_mm512_sub_ps(_mm512_setzero_ps(), o), inv);
    const __m512 t1 = _mm512_mul_ps(_mm512_sub_ps(_mm512_set1_ps(v.dim[a]), o), inv);
    tmin = fmax16(tmin, fmin16(t0, t1));
    tmax = fmin16(tmax, fmax16(t0, t1));
  }
  const __mmask16 past_end = _mm512_cmp_ps_mask(px, _mm512_set1_ps(static_cast<float>(c.width)), _CMP_GE_OQ);
  r.origin = {m[3], m[7], m[11]};
  _mm512_store_ps(r.dx, d[0]);
  _mm512_store_ps(r.dy, d[1]);
  _mm512_store_ps(r.dz, d[2]);
  _mm512_store_ps(r.tnear, _mm512_mask_mov_ps(tmin, past_end, one));
  _mm512_store_ps(r.tfar, _mm512_mask_mov_ps(tmax, past_end, _mm512_setzero_ps()));
}

// The one-ray loop's finish() for pixels (x0 + lane, y) of a marched packet: the hit origin +
// dir * t and the gradient normalised (g * (1 / length(g)), invalid where that length is not
// > 0); no hit: (0, 0, 0), invalid. Lanes at x >= width write nothing.
KFUSION_AVX512 void write_packet(const RayPacket& rays, const PacketHits& hits, int x0, int width, Float3* vertex,
                                 Float3* normal) {
  alignas(64) float out[6][16];
  const __m512 t = _mm512_load_ps(hits.t), zero = _mm512_setzero_ps();
  const __mmask16 found = _mm512_cmp_ps_mask(t, zero, _CMP_GT_OQ);
  const __m512 gx = _mm512_maskz_mov_ps(found, _mm512_load_ps(hits.gx));
  const __m512 gy = _mm512_maskz_mov_ps(found, _mm512_load_ps(hits.gy));
  const __m512 gz = _mm512_maskz_mov_ps(found, _mm512_load_ps(hits.gz));
  const __m512 len = _mm512_sqrt_ps(_mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(gx, gx), _mm512_mul_ps(gy, gy)), _mm512_mul_ps(gz, gz)));
  const __mmask16 valid = found & _mm512_cmp_ps_mask(len, zero, _CMP_GT_OQ);
  const __m512 inv_len = _mm512_div_ps(_mm512_set1_ps(1.0f), len);
  __m512 px, py, pz;
  position(_mm512_set1_ps(rays.origin.x), _mm512_set1_ps(rays.origin.y), _mm512_set1_ps(rays.origin.z),
           _mm512_load_ps(rays.dx), _mm512_load_ps(rays.dy), _mm512_load_ps(rays.dz), t, px, py, pz);
  _mm512_store_ps(out[0], _mm512_maskz_mov_ps(found, px));
  _mm512_store_ps(out[1], _mm512_maskz_mov_ps(found, py));
  _mm512_store_ps(out[2], _mm512_maskz_mov_ps(found, pz));
  _mm512_store_ps(out[3], _mm512_mask_mov_ps(_mm512_set1_ps(kInvalidNormal), valid, _mm512_mul_ps(gx, inv_len)));
  _mm512_store_ps(out[4], _mm512_maskz_mov_ps(valid, _mm512_mul_ps(gy, inv_len)));
  _mm512_store_ps(out[5], _mm512_maskz_mov_ps(valid, _mm512_mul_ps(gz, inv_len)));
  for (int i = 0; i < 16 && x0 + i < width; ++i) {
    vertex[x0 + i] = {out[0][i], out[1][i], out[2][i]};
    normal[x0 + i] = {out[3][i], out[4][i], out[5][i]};
  }
}

// Packets marched together (march_packets()): 64 pixels of a row, so that four independent
// chains of gathers overlap where one packet left the core waiting on each.
constexpr int kPacketsPerGroup = 4;

__attribute__((target("avx512f"))) void raycast_row_avx512(const VolumeView& v, const RaycastCamera& c, int y,
                                                           Float3* vertex, Float3* normal) {
  RayPacket rays[kPacketsPerGroup];
  PacketHits hits[kPacketsPerGroup]{};  // gradients are written only where some lane hit: zeros elsewhere
  const MarchShared shared(v, Float3{c.pose.m[3], c.pose.m[7], c.pose.m[11]}, c.step, c.largestep);
  for (int x0 = 0; x0 < c.width; x0 += 16 * kPacketsPerGroup) {
    for (int i = 0; i < kPacketsPerGroup; ++i) rays16(v, c, x0 + 16 * i, y, rays[i]);  // past the row's end: no rays
    march_packets<kPacketsPerGroup>(v, shared, rays, hits);
    for (int i = 0; i < kPacketsPerGroup && x0 + 16 * i < c.width; ++i)
      write_packet(rays[i], hits[i], x0 + 16 * i, c.width, vertex, normal);
  }
}

}  // namespace

#pragma GCC diagnostic pop

PacketRow packet_row(const VolumeShape& volume) {
  return __builtin_cpu_supports("avx512f") && volume.res[0] >= 2 ? raycast_row_avx512 : nullptr;
}

#else

PacketRow packet_row(const VolumeShape&) { return nullptr; }

#endif

}  // namespace slamperf::kfusion
