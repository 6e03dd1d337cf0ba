// The AVX-512 row kernel: tsdf_integration.cpp's portable loop, operation for operation, 16
// voxels per step. GCC's own vectorisation of that loop emulates the depth gather with 16
// scalar loads (its generic tuning turns gathers off); here it is one vgatherdps. No FMA and
// the same order of every rounding, so the voxels are bit-identical to the portable kernel's.
// Only the function carries the target attribute (not the file's flags), so nothing else
// compiled here can pick up AVX-512 instructions; it is called only where the CPU has them.
#if defined(__x86_64__)

#include "tsdf_integration.h"

#include "tsdf_blocks.h"

#include <immintrin.h>

namespace slamperf::kfusion {

// GCC 12's own avx512fintrin.h initialises its "undefined" vectors from themselves, which
// -Wmaybe-uninitialized reports once the intrinsics are inlined here (a header false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
__attribute__((target("avx512f"))) RowResult integrate_row_avx512(Voxel* row, int first, int last, Float3 a,
                                                                  Float3 b, const RowParams& p) {
  RowResult r;
  const __m512 lane = _mm512_setr_ps(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512 ax = _mm512_set1_ps(a.x), ay = _mm512_set1_ps(a.y), az = _mm512_set1_ps(a.z);
  const __m512 bx = _mm512_set1_ps(b.x), by = _mm512_set1_ps(b.y), bz = _mm512_set1_ps(b.z);
  const __m512 fx = _mm512_set1_ps(p.fx), fy = _mm512_set1_ps(p.fy);
  const __m512 cx = _mm512_set1_ps(p.cx), cy = _mm512_set1_ps(p.cy);
  const __m512 W = _mm512_set1_ps(p.width), H = _mm512_set1_ps(p.height);
  const __m512 W1 = _mm512_set1_ps(p.width - 1), H1 = _mm512_set1_ps(p.height - 1);
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f), half = _mm512_set1_ps(0.5f);
  const __m512 minus_one = _mm512_set1_ps(-1.0f), znear = _mm512_set1_ps(1e-4f);
  const __m512 neg_mu = _mm512_set1_ps(-p.mu), inv_mu = _mm512_set1_ps(p.inv_mu);
  const __m512 inv_scale = _mm512_set1_ps(1.0f / kTsdfScale), scale = _mm512_set1_ps(kTsdfScale);
  const __m512i stride = _mm512_set1_epi32(p.stride);
  const __m512i max_weight = _mm512_set1_epi32(kMaxWeight), one_i = _mm512_set1_epi32(1);
  const __m512i low16 = _mm512_set1_epi32(0xffff), empty = _mm512_set1_epi32(static_cast<int>(kTsdfScale));
  int32_t* words = reinterpret_cast<int32_t*>(row);

  for (int x0 = first; x0 <= last; x0 += 16) {
    const int n = last - x0 + 1;
    const __mmask16 live = n >= 16 ? __mmask16(0xffff) : __mmask16((1u << n) - 1);
    const __m512 t = _mm512_add_ps(_mm512_set1_ps(static_cast<float>(x0)), lane);  // exact: x < 2^24
    const __m512 px = _mm512_add_ps(ax, _mm512_mul_ps(bx, t));
    const __m512 py = _mm512_add_ps(ay, _mm512_mul_ps(by, t));
    const __m512 pz = _mm512_add_ps(az, _mm512_mul_ps(bz, t));
    const __m512 iz = _mm512_div_ps(one, pz);
    const __m512 fu = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(_mm512_mul_ps(fx, px), iz), cx), half);
    const __m512 fv = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(_mm512_mul_ps(fy, py), iz), cy), half);
    // Ordered comparisons: false for NaN, as in the portable loop.
    __mmask16 update = live & _mm512_cmp_ps_mask(pz, znear, _CMP_GE_OQ) & _mm512_cmp_ps_mask(fu, zero, _CMP_GE_OQ) &
                       _mm512_cmp_ps_mask(fu, W, _CMP_LT_OQ) & _mm512_cmp_ps_mask(fv, zero, _CMP_GE_OQ) &
                       _mm512_cmp_ps_mask(fv, H, _CMP_LT_OQ);
    // fu > 0 ? (fu < W - 1 ? fu : W - 1) : 0, and the same for fv.
    const __m512 cu = _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(fu, zero, _CMP_GT_OQ),
                                          _mm512_mask_blend_ps(_mm512_cmp_ps_mask(fu, W1, _CMP_LT_OQ), W1, fu));
    const __m512 cv = _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(fv, zero, _CMP_GT_OQ),
                                          _mm512_mask_blend_ps(_mm512_cmp_ps_mask(fv, H1, _CMP_LT_OQ), H1, fv));
    const __m512i pixel = _mm512_add_epi32(_mm512_mullo_epi32(_mm512_cvttps_epi32(cv), stride), _mm512_cvttps_epi32(cu));
    const __m512 d = _mm512_mask_i32gather_ps(zero, live, pixel, p.depth, 4);
    const __m512 ux = _mm512_mul_ps(px, iz), uy = _mm512_mul_ps(py, iz);
    const __m512 norm = _mm512_add_ps(_mm512_add_ps(one, _mm512_mul_ps(ux, ux)), _mm512_mul_ps(uy, uy));
    const __m512 diff = _mm512_mul_ps(_mm512_sub_ps(d, pz), _mm512_sqrt_ps(norm));
    update &= _mm512_cmp_ps_mask(d, zero, _CMP_GT_OQ) & _mm512_cmp_ps_mask(diff, neg_mu, _CMP_GT_OQ);
    const __m512 scaled = _mm512_mul_ps(diff, inv_mu);
    const __m512 sdf = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(scaled, one, _CMP_LT_OQ), one, scaled);

    const __m512i bits = _mm512_maskz_loadu_epi32(live, words + x0);
    const __m512i old_tsdf = _mm512_srai_epi32(_mm512_slli_epi32(bits, 16), 16);
    const __m512i old_weight = _mm512_srai_epi32(bits, 16);
    const __m512 w = _mm512_cvtepi32_ps(old_weight);
    const __m512 mean = _mm512_div_ps(
        _mm512_add_ps(_mm512_mul_ps(w, _mm512_mul_ps(_mm512_cvtepi32_ps(old_tsdf), inv_scale)), sdf),
        _mm512_add_ps(w, one));
    // mean < -1 ? -1 : (1 < mean ? 1 : mean)
    const __m512 capped = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(one, mean, _CMP_LT_OQ), mean, one);
    const __m512 tsdf = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(mean, minus_one, _CMP_LT_OQ), capped, minus_one);
    const __m512i new_tsdf = _mm512_cvttps_epi32(_mm512_mul_ps(tsdf, scale));
    const __m512i new_weight = _mm512_min_epi32(_mm512_add_epi32(old_weight, one_i), max_weight);
    const __m512i new_bits = _mm512_or_si512(_mm512_and_si512(new_tsdf, low16), _mm512_slli_epi32(new_weight, 16));
    const __m512i out = _mm512_mask_blend_epi32(update, bits, new_bits);
    _mm512_mask_storeu_epi32(words + x0, update, out);  // the others keep their value
    r.updated += static_cast<uint32_t>(__builtin_popcount(update));

    // Blocks with a non-empty voxel: lane i is voxel x0 + i, in block (x0 + i) >> 3; the 16
    // lanes span at most three blocks.
    const __mmask16 nonempty = _mm512_mask_cmpneq_epi32_mask(live, _mm512_and_si512(out, low16), empty);
    if (nonempty) {
      const uint32_t m = static_cast<uint32_t>(nonempty) << (x0 & (kBlockSize - 1));
      const uint64_t in_blocks = ((m & 0xffu) ? 1u : 0u) | ((m & 0xff00u) ? 2u : 0u) | ((m & 0xff0000u) ? 4u : 0u);
      r.nonempty_blocks |= in_blocks << (x0 >> kBlockShift);
    }
  }
  return r;
}
#pragma GCC diagnostic pop

}  // namespace slamperf::kfusion

#endif
