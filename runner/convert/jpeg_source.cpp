// JPEG through libjpeg-turbo with OpenCV's settings for IMREAD_UNCHANGED (libjpeg's default
// IDCT and upsampling; colour as RGB, grey as grey; CMYK converted with OpenCV's formula), so
// pixels are identical to what OpenCV decoded.
#include <csetjmp>
#include <cstdio>
#include <vector>

// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>

#include "runner/convert/image_source.h"
#include "runner/convert/pixel_rows.h"

namespace slamperf::convert {
namespace {

struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
};

// Fatal errors longjmp back; warnings (a truncated scan is filled in and decoded, as OpenCV
// accepts it) are not printed.
void on_jpeg_error(j_common_ptr info) { std::longjmp(static_cast<ErrorManager*>(info->client_data)->jump, 1); }
void on_jpeg_message(j_common_ptr, int) {}

// Kept apart from any object with a destructor: libjpeg's longjmp lands in these frames.
bool read_header(jpeg_decompress_struct* info, ErrorManager* err, FILE* f) {
  if (setjmp(err->jump)) return false;
  jpeg_stdio_src(info, f);
  jpeg_read_header(info, TRUE);
  return true;
}

bool start_decompress(jpeg_decompress_struct* info, ErrorManager* err, J_COLOR_SPACE space) {
  if (setjmp(err->jump)) return false;
  info->out_color_space = space;
  jpeg_start_decompress(info);
  return true;
}

bool read_scanline(jpeg_decompress_struct* info, ErrorManager* err, JSAMPROW row) {
  if (setjmp(err->jump)) return false;
  jpeg_read_scanlines(info, &row, 1);
  return true;
}

void finish(jpeg_decompress_struct* info, ErrorManager* err) {
  if (setjmp(err->jump)) return;
  jpeg_finish_decompress(info);
}

// OpenCV's icvCvt_CMYK2BGR_8u_C4C3R, written as RGB: each of C, M, Y becomes k - (255 - v) * k / 256.
void cmyk_to_rgb(const uint8_t* cmyk, uint8_t* rgb, uint32_t width) {
  for (uint32_t x = 0; x < width; ++x, cmyk += 4, rgb += 3) {
    const int k = cmyk[3];
    for (int c = 0; c < 3; ++c) rgb[c] = static_cast<uint8_t>(k - (((255 - cmyk[c]) * k) >> 8));
  }
}

class JpegSource final : public ImageSource {
 public:
  explicit JpegSource(FILE* f) : file_(f) {
    info_ptr_.err = jpeg_std_error(&err_.base);
    err_.base.error_exit = on_jpeg_error;
    err_.base.emit_message = on_jpeg_message;
    info_ptr_.client_data = &err_;  // for on_jpeg_error: casting `err` would need stricter alignment
    jpeg_create_decompress(&info_ptr_);
  }
  ~JpegSource() override {
    jpeg_destroy_decompress(&info_ptr_);
    std::fclose(file_);
  }
  JpegSource(const JpegSource&) = delete;
  JpegSource& operator=(const JpegSource&) = delete;

  bool start() {
    if (!read_header(&info_ptr_, &err_, file_)) return false;
    info_.width = info_ptr_.image_width;
    info_.height = info_ptr_.image_height;
    info_.channels = info_ptr_.num_components > 1 ? 3 : 1;
    info_.bits = 8;
    return true;
  }

  const ImageInfo& info() const override { return info_; }

  bool read(dataset::PixelFormat target, uint8_t* out) override {
    const uint32_t width = info_.width;
    const bool cmyk = info_ptr_.num_components == 4;
    const J_COLOR_SPACE space = info_.channels == 1 ? JCS_GRAYSCALE : cmyk ? JCS_CMYK : JCS_RGB;
    if (!start_decompress(&info_ptr_, &err_, space)) return false;
    const RowLayout decoded{info_.channels, false};
    const bool direct = !cmyk && is_plain_copy(decoded, target);
    const size_t out_row = static_cast<size_t>(width) * dataset::bytes_per_pixel(target);
    if (!direct) {
      scanline_.resize(static_cast<size_t>(width) * 4);
      if (cmyk) rgb_.resize(static_cast<size_t>(width) * 3);
    }
    for (uint32_t y = 0; y < info_.height; ++y) {
      uint8_t* dst = out + y * out_row;
      if (!read_scanline(&info_ptr_, &err_, direct ? dst : scanline_.data())) return false;
      if (direct) continue;
      if (cmyk) {
        cmyk_to_rgb(scanline_.data(), rgb_.data(), width);
        convert_row(rgb_.data(), RowLayout{3, false}, target, dst, width);
      } else {
        convert_row(scanline_.data(), decoded, target, dst, width);
      }
    }
    // OpenCV keeps an image whose rows were all read even if the end of the file is damaged.
    finish(&info_ptr_, &err_);
    return true;
  }

 private:
  FILE* file_;
  ErrorManager err_{};
  jpeg_decompress_struct info_ptr_{};
  ImageInfo info_;
  std::vector<uint8_t> scanline_, rgb_;
};

}  // namespace

std::unique_ptr<ImageSource> open_jpeg(const std::filesystem::path& file) {
  FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) return nullptr;
  auto source = std::make_unique<JpegSource>(f);
  if (!source->start()) return nullptr;
  return source;
}

}  // namespace slamperf::convert
