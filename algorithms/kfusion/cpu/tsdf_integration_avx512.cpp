// The AVX-512 row kernel: tsdf_integration.cpp's portable loop, operation for operation, 16
// voxels per step. GCC's own vectorisation of that loop emulates the depth gather with 16
// scalar loads (its generic tuning turns gathers off); here it is one vgatherdps. No FMA and
// the same order of every rounding, so the voxels are bit-identical to the portable kernel's.
// Only the function carries the target attribute (not the file's flags), so nothing else
// compiled here can pick up AVX-512 instructions; it is called only where the CPU has them.
#if defined(__x86_64__)

#include "tsdf_integration.h"

#include "kfusion_types.h"
#include "tsdf_blocks.h"

#include <immintrin.h>

namespace slamperf::kfusion {

// GCC 12's own avx512fintrin.h initialises its "undefined" vectors from themselves, which
// -Wmaybe-uninitialized and -Wuninitialized report once the intrinsics are inlined here (a
// header false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

namespace {

// One window of 16 voxels projected: what its depth read and its sdf need.
struct WindowProjection {
  __m512 pz;       // voxel depth in the camera
  __m512 ray;      // sqrt(1 + (x/z)^2 + (y/z)^2) / mu: the sdf per metre of depth difference
  __m512i pixel;   // the pixel each lane reads (valid where `inside`)
  __mmask16 inside;
};

// A window's homogeneous image coordinates, depth, 1 / z and sqrt(q) (LineProjection): the
// projection's first half, up to its division and square root.
struct WindowStart {
  __m512 hu, hv, pz, iz, root_q;
  __mmask16 live;  // the lanes on the line
};

// The voxels a + t * b of one line projected into the image, 16 at a time, in two halves
// (start, then finish) that the kernel runs for different windows: the portable loop's
// operations on the line's LineProjection, in its order.
class LineProjector {
 public:
  __attribute__((target("avx512f"))) LineProjector(const LineProjection& l, int last, const RowParams& p)
      : u0_(_mm512_set1_ps(l.u0)), u1_(_mm512_set1_ps(l.u1)), v0_(_mm512_set1_ps(l.v0)), v1_(_mm512_set1_ps(l.v1)),
        z0_(_mm512_set1_ps(l.z0)), z1_(_mm512_set1_ps(l.z1)), q0_(_mm512_set1_ps(l.q0)), q1_(_mm512_set1_ps(l.q1)),
        q2_(_mm512_set1_ps(l.q2)), stride_(_mm512_set1_epi32(p.stride)),
        width_bits_(_mm512_castps_si512(_mm512_set1_ps(p.width))),
        height_bits_(_mm512_castps_si512(_mm512_set1_ps(p.height))),
        znear_bits_(_mm512_castps_si512(_mm512_set1_ps(1e-4f))), last_(last) {}

  // The window of voxels x0 .. x0 + 15 (those past `last` not on the line), t = x0 + lane.
  __attribute__((target("avx512f"), always_inline)) inline WindowStart start(int x0, __m512 t) const {
    const int n = last_ - x0 + 1;
    WindowStart s;
    s.live = n >= 16 ? __mmask16(0xffff) : n > 0 ? __mmask16((1u << n) - 1) : __mmask16(0);
    s.hu = _mm512_add_ps(u0_, _mm512_mul_ps(u1_, t));
    s.hv = _mm512_add_ps(v0_, _mm512_mul_ps(v1_, t));
    s.pz = _mm512_add_ps(z0_, _mm512_mul_ps(z1_, t));
    s.iz = _mm512_div_ps(_mm512_set1_ps(1.0f), s.pz);
    s.root_q = _mm512_sqrt_ps(_mm512_add_ps(_mm512_mul_ps(_mm512_add_ps(_mm512_mul_ps(q2_, t), q1_), t), q0_));
    return s;
  }

  __attribute__((target("avx512f"), always_inline)) inline WindowProjection finish(const WindowStart& s) const {
    WindowProjection w;
    w.pz = s.pz;
    const __m512 fu = _mm512_mul_ps(s.hu, s.iz), fv = _mm512_mul_ps(s.hv, s.iz);
    // The portable loop's float comparisons, made on the floats' bits as integers (the float
    // compares held the loop up); the masks are the same:
    // - fu in [+0, W) as unsigned bits < bits(W): a float >= +0 orders as its bits, a negative
    //   one, -0 or a NaN reads above bits(W) (the portable loop tests the bits too).
    // - pz >= znear as signed bits: a negative pz (or -0) reads negative; a NaN pz reads large
    //   but makes fu NaN, which the test on fu rejects.
    w.inside = _mm512_mask_cmpge_epi32_mask(s.live, _mm512_castps_si512(s.pz), znear_bits_) &
               _mm512_cmplt_epu32_mask(_mm512_castps_si512(fu), width_bits_) &
               _mm512_cmplt_epu32_mask(_mm512_castps_si512(fv), height_bits_);
    // (int)fu, (int)fv: the pixel the portable loop's clamped read gives the lanes inside.
    w.pixel = _mm512_add_epi32(_mm512_mullo_epi32(_mm512_cvttps_epi32(fv), stride_), _mm512_cvttps_epi32(fu));
    w.ray = _mm512_mul_ps(s.root_q, s.iz);
    return w;
  }

 private:
  __m512 u0_, u1_, v0_, v1_, z0_, z1_, q0_, q1_, q2_;
  __m512i stride_, width_bits_, height_bits_, znear_bits_;
  int last_;
};

}  // namespace

__attribute__((target("avx512f"))) RowResult integrate_row_avx512(Voxel* row, int16_t* tsdf_row, int first, int last,
                                                                  const LineProjection& l, const RowParams& p) {
  RowResult r;
  const __m512 lane = _mm512_setr_ps(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const LineProjector line(l, last, p);
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f), minus_one = _mm512_set1_ps(-1.0f);
  const __m512 inv_scale = _mm512_set1_ps(1.0f / kTsdfScale), scale = _mm512_set1_ps(kTsdfScale);
  const __m512i max_weight = _mm512_set1_epi32(kMaxWeight), one_i = _mm512_set1_epi32(1);
  const __m512i low16 = _mm512_set1_epi32(0xffff), empty = _mm512_set1_epi32(static_cast<int>(kTsdfScale));
  int32_t* words = reinterpret_cast<int32_t*>(row);

  // Two passes over the line. The first has no branch but its loop's: every window's
  // projection, depth and update mask, so the depth gathers of successive windows overlap (a
  // branch on each gather's result, mispredicted where the line enters or leaves the surface's
  // band, made each wait for the last). It is a pipeline of three windows: window i + 2's
  // division, window i + 1's pixel, and window i's gather and mask, so neither the division nor
  // the gather waits on the other's chain (the loop is bound by latency, not by its count of
  // instructions, so shallower pipelines were slower). The second pass updates the voxels,
  // branching on masks already known.
  constexpr int kVectors = kMaxVolumeResolution / 16 + 1;
  __m512 scaled_of[kVectors];
  __mmask16 update_of[kVectors];
  const int vectors = last >= first ? (last - first) / 16 + 1 : 0;
  __m512 t = _mm512_add_ps(_mm512_set1_ps(static_cast<float>(first)), lane);  // exact: x < 2^24
  const __m512 sixteen = _mm512_set1_ps(16.0f);
  WindowProjection window = line.finish(line.start(first, t));
  t = _mm512_add_ps(t, sixteen);
  WindowStart ahead = line.start(first + 16, t);
  for (int i = 0; i < vectors; ++i) {
    t = _mm512_add_ps(t, sixteen);
    // Windows past the line have no lane on it.
    WindowStart ahead2 = line.start(first + 16 * (i + 2), t);
    WindowProjection next = line.finish(ahead);
    // Opaque to GCC, which would otherwise fold these back into the next iterations'
    // projections and so undo the order.
    asm("" : "+v"(ahead2.hu), "+v"(ahead2.hv), "+v"(ahead2.pz), "+v"(ahead2.iz), "+v"(ahead2.root_q));
    asm("" : "+v"(next.pz), "+v"(next.ray), "+v"(next.pixel), "+k"(next.inside));
    const __m512 d = _mm512_mask_i32gather_ps(zero, window.inside, window.pixel, p.depth, 4);
    const __m512 scaled = _mm512_mul_ps(_mm512_sub_ps(d, window.pz), window.ray);  // SLAMBench's diff / mu
    update_of[i] =
        // d > 0 as signed bits: a NaN d reads positive but makes `scaled` NaN, which fails the
        // ordered float comparison with -1.
        _mm512_mask_cmpgt_epi32_mask(window.inside, _mm512_castps_si512(d), _mm512_setzero_si512()) &
        _mm512_cmp_ps_mask(scaled, minus_one, _CMP_GT_OQ);
    // The sdf is min(scaled, 1), taken in the second pass where a mean needs it (a sixth of the
    // windows; this pass is the longer one).
    scaled_of[i] = scaled;
    window = next;
    ahead = ahead2;
  }
  for (int i = 0; i < vectors; ++i) {
    const __mmask16 update = update_of[i];
    if (!update) continue;  // behind the surface, or no depth: nothing to read or write
    const int x0 = first + 16 * i;
    const __m512 scaled = scaled_of[i];  // the sdf before its cap at 1
    const __m512i bits = _mm512_maskz_loadu_epi32(update, words + x0);
    const __m512i old_weight = _mm512_srai_epi32(bits, 16);
    const __m512i new_weight = _mm512_slli_epi32(_mm512_min_epi32(_mm512_add_epi32(old_weight, one_i), max_weight), 16);
    const __m512i old_tsdf16 = _mm512_and_si512(bits, low16);
    // Free space seen again (sdf 1 onto an empty voxel): the weighted mean is exactly 1
    // ((w * 1 + 1) / (w + 1); 32766 * (1 / 32766.f) is exactly 1), so the voxel stays empty
    // and only its weight moves (so the tsdf plane, empty too, stays). Most updated voxels are
    // such; the mean is computed only where some lane differs. (sdf 1 is scaled >= 1.)
    const __mmask16 free_space =
        _mm512_mask_cmpeq_epi32_mask(_mm512_cmp_ps_mask(scaled, one, _CMP_GE_OQ), old_tsdf16, empty);
    if (free_space == update) {
      _mm512_mask_storeu_epi32(words + x0, update, _mm512_or_si512(empty, new_weight));
      r.updated += static_cast<uint32_t>(__builtin_popcount(update));
      continue;
    }
    // min(a, b) is a < b ? a : b: the portable loop's `scaled < 1 ? scaled : 1`.
    const __m512 sdf = _mm512_min_ps(scaled, one);
    const __m512 w = _mm512_cvtepi32_ps(old_weight);
    const __m512i old_tsdf = _mm512_srai_epi32(_mm512_slli_epi32(bits, 16), 16);
    const __m512 mean = _mm512_div_ps(
        _mm512_add_ps(_mm512_mul_ps(w, _mm512_mul_ps(_mm512_cvtepi32_ps(old_tsdf), inv_scale)), sdf),
        _mm512_add_ps(w, one));
    // mean < -1 ? -1 : (1 < mean ? 1 : mean), as max(min(mean, 1), -1); they differ only for a
    // NaN mean, which needs a NaN sdf, and such a lane is not updated.
    const __m512 tsdf = _mm512_max_ps(_mm512_min_ps(mean, one), minus_one);
    const __m512i new_tsdf16 = _mm512_and_si512(_mm512_cvttps_epi32(_mm512_mul_ps(tsdf, scale)), low16);
    _mm512_mask_storeu_epi32(words + x0, update, _mm512_or_si512(new_tsdf16, new_weight));
    if (tsdf_row) _mm512_mask_cvtepi32_storeu_epi16(tsdf_row + x0, update, new_tsdf16);  // the low halves
    r.updated += static_cast<uint32_t>(__builtin_popcount(update));

    // Blocks this call writes a non-empty value into: lane i is voxel x0 + i, in block
    // (x0 + i) >> 3; the 16 lanes span at most three blocks.
    const __mmask16 nonempty = _mm512_mask_cmpneq_epi32_mask(update, new_tsdf16, empty);
    const uint32_t m = static_cast<uint32_t>(nonempty) << (x0 & (kBlockSize - 1));
    const uint64_t in_blocks = uint64_t{(m & 0xffu) != 0} | uint64_t{(m & 0xff00u) != 0} << 1 |
                               uint64_t{(m & 0xff0000u) != 0} << 2;
    r.nonempty_blocks |= in_blocks << (x0 >> kBlockShift);
  }
  return r;
}
#pragma GCC diagnostic pop

}  // namespace slamperf::kfusion

#endif
