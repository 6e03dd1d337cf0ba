// Conversion of decoded 8-bit rows (grey, RGB or BGR, with or without a trailing alpha channel)
// to the container's Rgb8 and Grey8 pixel formats, with exactly the arithmetic of OpenCV's
// cvtColor (so converted sequences keep the checksums they had when OpenCV decoded them).
#pragma once

#include <cstdint>

#include "runner/dataset/sensor.h"

namespace slamperf::convert {

struct RowLayout {
  int channels = 1;   // 1 (grey), 3 (colour) or 4 (colour + alpha)
  bool bgr = false;   // colour channels in B, G, R order (OpenCV's), else R, G, B
};

// Writes `width` pixels of `target` (Rgb8 or Grey8) from `src`. Grey from colour is
// (9798 R + 19235 G + 3735 B + 2^14) >> 15, OpenCV's fixed-point BT.601 weights.
void convert_row(const uint8_t* src, RowLayout layout, dataset::PixelFormat target, uint8_t* dst, uint32_t width);

// Whether rows of `layout` are already `target`'s bytes (a plain copy).
bool is_plain_copy(RowLayout layout, dataset::PixelFormat target);

}  // namespace slamperf::convert
