#include "block_reach.h"

#include "simd_clones.h"

#include <algorithm>

namespace slamperf::kfusion {

namespace {

inline uint8_t min2(uint8_t a, uint8_t b) { return a < b ? a : b; }

// out[i] = min(a[i], b[i], c[i]) for i < n (a loop GCC vectorises, 64 bytes at a time in the
// AVX-512 clone; a, b, c may overlap).
KFUSION_SIMD_CLONES
void min3_rows(const uint8_t* a, const uint8_t* b, const uint8_t* c, uint8_t* __restrict out, size_t n) {
  for (size_t i = 0; i < n; ++i) out[i] = min2(min2(a[i], b[i]), c[i]);
}

// r[i] = min(r[i], nb[i] + 1) for i < n.
KFUSION_SIMD_CLONES
void raise_and_min(const uint8_t* __restrict nb, uint8_t* __restrict r, size_t n) {
  for (size_t i = 0; i < n; ++i) r[i] = min2(r[i], static_cast<uint8_t>(nb[i] + 1));
}

// dst = the minimum of src over each byte and its neighbours `stride` before and after, in
// groups of `count` such steps (a neighbour outside its group is the byte itself): one axis of
// the grid (stride 1 along x, a line along y, a slice along z). Long contiguous runs, so that
// the vectorised loop does the work.
void min_along(const uint8_t* src, uint8_t* dst, size_t stride, size_t count, size_t total) {
  const size_t group = stride * count;
  if (count < 2) {
    std::copy(src, src + total, dst);
    return;
  }
  if (stride == 1) {  // x: the whole array at once, then each line's two ends again
    min3_rows(src, src + 1, src + 2, dst + 1, total - 2);
    for (size_t g = 0; g < total; g += group) {
      dst[g] = min2(src[g], src[g + 1]);
      dst[g + group - 1] = min2(src[g + group - 2], src[g + group - 1]);
    }
    return;
  }
  for (size_t g = 0; g < total; g += group) {
    const uint8_t* s = src + g;
    uint8_t* d = dst + g;
    min3_rows(s, s, s + stride, d, stride);
    min3_rows(s, s + stride, s + 2 * stride, d + stride, (count - 2) * stride);
    min3_rows(s + (count - 2) * stride, s + (count - 1) * stride, s + (count - 1) * stride, d + (count - 1) * stride, stride);
  }
}

}  // namespace

void BlockReach::compute(const uint8_t* occupied, const BlockGrid& g) {
  const size_t blocks = g.blocks();
  reach.resize(blocks + kTailBytes);
  for (size_t b = 0; b < blocks; ++b) reach[b] = occupied[b] ? 0 : kMaxBlockReach;
  for (size_t i = blocks; i < reach.size(); ++i) reach[i] = 0;
  // r = min(r, 1 + min over the 26 neighbours' r): after k rounds every block within k of an
  // occupied one holds its distance; kMaxBlockReach - 1 rounds leave the rest at the cap.
  tmp_.resize(blocks);
  nb_.resize(blocks);
  for (int round = 1; round < kMaxBlockReach; ++round) {
    // The minimum over each block's 3 x 3 x 3 neighbourhood (clipped to the grid), an axis at
    // a time.
    const size_t nx = static_cast<size_t>(g.n[0]), nxy = nx * static_cast<size_t>(g.n[1]);
    min_along(reach.data(), tmp_.data(), 1, nx, blocks);
    min_along(tmp_.data(), nb_.data(), nx, static_cast<size_t>(g.n[1]), blocks);
    min_along(nb_.data(), tmp_.data(), nxy, static_cast<size_t>(g.n[2]), blocks);
    raise_and_min(tmp_.data(), reach.data(), blocks);
  }
}

}  // namespace slamperf::kfusion
