#include "runner/convert/pixel_rows.h"

#include <cstring>

#include "runner/common/error.h"

namespace slamperf::convert {
namespace {

// OpenCV's RY15, GY15, BY15: BT.601's 0.299, 0.587, 0.114 in 15-bit fixed point.
constexpr int kRedWeight = 9798, kGreenWeight = 19235, kBlueWeight = 3735, kShift = 15;

uint8_t grey_of(int r, int g, int b) {
  return static_cast<uint8_t>((r * kRedWeight + g * kGreenWeight + b * kBlueWeight + (1 << (kShift - 1))) >> kShift);
}

}  // namespace

bool is_plain_copy(RowLayout layout, dataset::PixelFormat target) {
  return (target == dataset::PixelFormat::Grey8 && layout.channels == 1) ||
         (target == dataset::PixelFormat::Rgb8 && layout.channels == 3 && !layout.bgr);
}

void convert_row(const uint8_t* src, RowLayout layout, dataset::PixelFormat target, uint8_t* dst, uint32_t width) {
  SLAMPERF_CHECK(layout.channels == 1 || layout.channels == 3 || layout.channels == 4);
  SLAMPERF_CHECK(target == dataset::PixelFormat::Rgb8 || target == dataset::PixelFormat::Grey8);
  const size_t step = static_cast<size_t>(layout.channels);
  if (is_plain_copy(layout, target)) {
    std::memcpy(dst, src, step * width);
    return;
  }
  const int r_at = layout.bgr ? 2 : 0, b_at = layout.bgr ? 0 : 2;
  if (target == dataset::PixelFormat::Rgb8) {
    for (uint32_t x = 0; x < width; ++x, src += step, dst += 3) {
      if (layout.channels == 1) {
        dst[0] = dst[1] = dst[2] = src[0];
      } else {
        dst[0] = src[r_at], dst[1] = src[1], dst[2] = src[b_at];
      }
    }
    return;
  }
  for (uint32_t x = 0; x < width; ++x, src += step) dst[x] = grey_of(src[r_at], src[1], src[b_at]);
}

}  // namespace slamperf::convert
