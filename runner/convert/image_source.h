// One opened image file, header read, pixels not yet decoded. The PNG and JPEG readers decode
// through libpng and libjpeg-turbo directly; other formats go through the optional OpenCV
// codec module (image_codec_module.h), so the runner itself links no image-codec stack.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>

#include "runner/dataset/sensor.h"

namespace slamperf::convert {

// The image as OpenCV's imread(IMREAD_UNCHANGED) would see it: decode_image()'s checks and
// messages depend only on this, whichever reader opened the file.
struct ImageInfo {
  uint32_t width = 0;
  uint32_t height = 0;
  int bits = 8;      // bits per channel: 8, 16, or 0 (floating point)
  int channels = 1;  // 1 (grey), 3 (colour) or 4 (colour + alpha)
};

class ImageSource {
 public:
  virtual ~ImageSource() = default;
  virtual const ImageInfo& info() const = 0;
  // Decodes into `out` (width * height * bytes_per_pixel(target) bytes) converted to `target`,
  // one of the formats info() is accepted for. False when the pixel data turns out corrupt.
  virtual bool read(dataset::PixelFormat target, uint8_t* out) = 0;
};

// nullptr when the file is not a readable PNG (JPEG) header.
std::unique_ptr<ImageSource> open_png(const std::filesystem::path& file);
std::unique_ptr<ImageSource> open_jpeg(const std::filesystem::path& file);

}  // namespace slamperf::convert
