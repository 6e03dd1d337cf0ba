#include "tsdf_integration.h"

#include "simd_clones.h"
#include "tsdf_blocks.h"

#include <bit>
#include <cmath>
#include <cstring>

namespace slamperf::kfusion {

#if defined(__x86_64__)
RowResult integrate_row_avx512(Voxel* row, int16_t* tsdf_row, int first, int last, const LineProjection& l,
                               const RowParams& p);
#endif

static_assert(std::endian::native == std::endian::little && sizeof(Voxel) == 4,
              "the row kernels read a voxel as one 32-bit word: tsdf in the low half");

namespace {

// Branch-free (every condition is a mask, voxels that are not updated are written back
// unchanged) and on 32-bit lanes only (a voxel is handled as one word), so the loop vectorises:
// 4 lanes with SSE2, 8 in the AVX2 clone (its AVX-512 form is tsdf_integration_avx512.cpp).
KFUSION_AVX2_CLONES
uint32_t update_row(Voxel* __restrict row, int first, int last, const LineProjection& L, const RowParams& P) {
  uint32_t updated = 0;
  const float W = P.width, H = P.height;
  const uint32_t width_bits = std::bit_cast<uint32_t>(W), height_bits = std::bit_cast<uint32_t>(H);
  const int stride = P.stride;
  const float* __restrict depth = P.depth;
#pragma omp simd reduction(+ : updated)
  for (int x = first; x <= last; ++x) {
    const float t = static_cast<float>(x);
    const float hu = L.u0 + L.u1 * t, hv = L.v0 + L.v1 * t, pz = L.z0 + L.z1 * t;
    const float iz = 1.0f / pz;
    const float fu = hu * iz, fv = hv * iz;
    // fu in [+0, W) as its bits below W's (a negative float, -0 or a NaN reads above them: the
    // AVX-512 kernel's test; fu >= 0 would let -0 in); pz written so that NaN fails. `&`, not
    // `&&`: every condition is evaluated (no branches), which is what lets the loop vectorise.
    const bool inside = (pz >= 1e-4f) & (std::bit_cast<uint32_t>(fu) < width_bits) &
                        (std::bit_cast<uint32_t>(fv) < height_bits);
    // The pixel read is clamped into the image (NaN to 0) and so always valid; `inside`
    // decides whether it counts. Inside the image it is the pixel (int)fu, (int)fv.
    const float cu = fu > 0.0f ? (fu < W - 1 ? fu : W - 1) : 0.0f;
    const float cv = fv > 0.0f ? (fv < H - 1 ? fv : H - 1) : 0.0f;
    const float d = depth[static_cast<int>(cv) * stride + static_cast<int>(cu)];
    // SLAMBench's diff / mu: (d - z) sqrt(1 + (x/z)^2 + (y/z)^2) / mu.
    const float q = (L.q2 * t + L.q1) * t + L.q0;
    const float scaled = (d - pz) * (std::sqrt(q) * iz);
    const bool update = inside & (d > 0) & (scaled > -1.0f);
    // std::min / std::clamp spelt out on values (they return references, which the
    // vectoriser cannot follow); same comparisons, same results.
    const float sdf = scaled < 1.0f ? scaled : 1.0f;
    uint32_t bits;
    std::memcpy(&bits, row + x, sizeof bits);
    const int32_t old_tsdf = static_cast<int32_t>(bits << 16) >> 16;  // sign-extended low half
    const int32_t old_weight = static_cast<int32_t>(bits) >> 16;
    const float w = static_cast<float>(old_weight);
    const float mean = (w * (static_cast<float>(old_tsdf) * (1.0f / kTsdfScale)) + sdf) / (w + 1);
    const float tsdf = mean < -1.0f ? -1.0f : (1.0f < mean ? 1.0f : mean);
    const int32_t new_tsdf = static_cast<int32_t>(tsdf * kTsdfScale);
    const int32_t next_weight = old_weight + 1;
    const int32_t new_weight = kMaxWeight < next_weight ? kMaxWeight : next_weight;
    const uint32_t new_bits = (static_cast<uint32_t>(new_tsdf) & 0xffffu) | (static_cast<uint32_t>(new_weight) << 16);
    const uint32_t out = update ? new_bits : bits;
    std::memcpy(row + x, &out, sizeof out);
    updated += update ? 1u : 0u;
  }
  return updated;
}

RowResult integrate_row_portable(Voxel* row, int16_t* tsdf_row, int first, int last, const LineProjection& l,
                                 const RowParams& p) {
  RowResult r;
  r.updated = update_row(row, first, last, l, p);
  if (tsdf_row)  // every voxel of the range was written (most with its old value): copy them all
    for (int x = first; x <= last; ++x) tsdf_row[x] = row[x].tsdf;
  const int16_t empty = static_cast<int16_t>(kTsdfScale);
  for (int blk = first >> kBlockShift; blk <= last >> kBlockShift; ++blk) {
    const int x0 = blk << kBlockShift > first ? blk << kBlockShift : first;
    const int x1 = (blk << kBlockShift) + kBlockSize - 1 < last ? (blk << kBlockShift) + kBlockSize - 1 : last;
    bool any = false;
    for (int x = x0; x <= x1; ++x) any |= row[x].tsdf != empty;
    if (any) r.nonempty_blocks |= uint64_t{1} << blk;
  }
  return r;
}

}  // namespace

RowKernel row_kernel(IntegrationIsa isa) {
  switch (isa) {
    case IntegrationIsa::portable:
      return integrate_row_portable;
    case IntegrationIsa::avx512:
#if defined(__x86_64__)
      if (__builtin_cpu_supports("avx512f")) return integrate_row_avx512;
#endif
      return nullptr;
  }
  return nullptr;
}

IntegrationIsa best_integration_isa() {
  return row_kernel(IntegrationIsa::avx512) ? IntegrationIsa::avx512 : IntegrationIsa::portable;
}

const char* integration_isa_name(IntegrationIsa isa) {
  return isa == IntegrationIsa::avx512 ? "avx512" : "portable";
}

}  // namespace slamperf::kfusion
