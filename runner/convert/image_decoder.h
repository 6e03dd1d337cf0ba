// Decodes one image file (PNG and JPEG by the runner itself; BMP, TIFF, PNM, ... through the
// optional codec module, image_codec_module.h) into a tightly packed frame payload of the
// container's pixel formats, checking bit depth, channels and size. Pixels are those OpenCV's
// imread(IMREAD_UNCHANGED) + cvtColor gave, to the bit.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "runner/dataset/sensor.h"

namespace slamperf::convert {

struct ImageSize {
  uint32_t width = 0;
  uint32_t height = 0;
};

// Decodes `file` as `format` into `pixels` (resized to width*height*bpp):
//   Rgb8: 8-bit colour (BGR/BGRA converted to RGB; 8-bit grey expanded to RGB);
//   Grey8: 8-bit grey (8-bit colour converted to grey);
//   DepthU16: 16-bit single channel, raw values kept.
// If `expected` is non-zero the image must have that size. `origin` says where the file was
// listed ("rgb.txt:12"), for messages. Throws UserError naming the file and the problem.
ImageSize decode_image(const std::filesystem::path& file, dataset::PixelFormat format,
                       ImageSize expected, const std::string& origin, std::vector<uint8_t>& pixels);

}  // namespace slamperf::convert
