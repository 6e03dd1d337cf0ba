#include "raw_depth_max.h"

#include "simd_clones.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace slamperf::kfusion {

namespace {

// Row maxima in loops GCC vectorises (cloned for AVX2). At ratio 2 (640x480 input, 320x240
// compute) a row's pixels are the low halves of its 32-bit words: a strided 16-bit read did not
// vectorise, and a scalar scan left the workers idle meanwhile.
KFUSION_AVX2_CLONES
uint16_t max_of_row(const uint16_t* row, int n) {
  uint16_t m = 0;
  for (int x = 0; x < n; ++x) m = std::max(m, row[x]);
  return m;
}

KFUSION_AVX2_CLONES
uint32_t max_of_even_pixels(const uint16_t* row, int n) {
  uint32_t m = 0;
  for (int x = 0; x < n; ++x) {
    uint32_t w;
    std::memcpy(&w, row + 2 * x, sizeof w);
    m = std::max(m, w & 0xffffu);
  }
  return m;
}

}  // namespace

uint16_t raw_depth_max(const uint16_t* raw, size_t stride, int ratio, int width, int height) {
  static_assert(std::endian::native == std::endian::little, "an even pixel is a word's low half");
  uint16_t m = 0;
  for (int y = 0; y < height; ++y) {
    const uint16_t* row = raw + static_cast<size_t>(y * ratio) * stride;
    if (ratio == 1) {
      m = std::max(m, max_of_row(row, width));
    } else if (ratio == 2) {
      m = std::max(m, static_cast<uint16_t>(max_of_even_pixels(row, width)));
    } else {
      for (int x = 0; x < width; ++x) m = std::max(m, row[x * ratio]);
    }
  }
  return m;
}

}  // namespace slamperf::kfusion
