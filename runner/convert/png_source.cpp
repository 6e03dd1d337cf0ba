// PNG through libpng with the transforms OpenCV's PNG decoder applies for IMREAD_UNCHANGED
// (alpha stripped or kept, palette and 1/2/4-bit grey expanded), so pixels are identical.
#include <png.h>

#include <bit>
#include <cstdio>
#include <vector>

#include "runner/convert/image_source.h"
#include "runner/convert/pixel_rows.h"

namespace slamperf::convert {
namespace {

// libpng reports fatal errors by longjmp; warnings (benign chunk problems) are not ours to print.
void on_png_error(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void on_png_warning(png_structp, png_const_charp) {}

// Kept apart from any object with a destructor: libpng's longjmp lands in these frames.
bool read_header(png_structp png, png_infop info, FILE* f) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_read_info(png, info);
  return true;
}

bool read_rows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

class PngSource final : public ImageSource {
 public:
  PngSource(FILE* f, png_structp png, png_infop info) : file_(f), png_(png), info_ptr_(info) {}
  ~PngSource() override {
    png_destroy_read_struct(&png_, &info_ptr_, nullptr);
    std::fclose(file_);
  }
  PngSource(const PngSource&) = delete;
  PngSource& operator=(const PngSource&) = delete;

  bool start() {
    if (!read_header(png_, info_ptr_, file_)) return false;
    color_type_ = png_get_color_type(png_, info_ptr_);
    bit_depth_ = png_get_bit_depth(png_, info_ptr_);
    info_.width = png_get_image_width(png_, info_ptr_);
    info_.height = png_get_image_height(png_, info_ptr_);
    const bool transparent = png_get_valid(png_, info_ptr_, PNG_INFO_tRNS) != 0;
    switch (color_type_) {
      case PNG_COLOR_TYPE_RGB:
      case PNG_COLOR_TYPE_PALETTE: info_.channels = transparent ? 4 : 3; break;
      case PNG_COLOR_TYPE_GRAY_ALPHA:
      case PNG_COLOR_TYPE_RGB_ALPHA: info_.channels = 4; break;
      default: info_.channels = 1; break;
    }
    info_.bits = bit_depth_ == 16 ? 16 : 8;
    return true;
  }

  const ImageInfo& info() const override { return info_; }

  bool read(dataset::PixelFormat target, uint8_t* out) override {
    const size_t width = info_.width, height = info_.height;
    // libpng produces the target's bytes itself except for grey from colour.
    const bool colour_to_grey = target == dataset::PixelFormat::Grey8 && info_.channels != 1;
    if (target == dataset::PixelFormat::DepthU16) {
      if constexpr (std::endian::native == std::endian::little) png_set_swap(png_);
    } else {
      png_set_strip_alpha(png_);
      if (color_type_ == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png_);
      if ((color_type_ & PNG_COLOR_MASK_COLOR) == 0 && bit_depth_ < 8) png_set_expand_gray_1_2_4_to_8(png_);
      if (target == dataset::PixelFormat::Rgb8 || colour_to_grey) png_set_gray_to_rgb(png_);
    }
    const size_t row_bytes = width * dataset::bytes_per_pixel(colour_to_grey ? dataset::PixelFormat::Rgb8 : target);
    uint8_t* base = out;
    if (colour_to_grey) {
      scratch_.resize(row_bytes * height);
      base = scratch_.data();
    }
    rows_.resize(height);
    for (size_t y = 0; y < height; ++y) rows_[y] = base + y * row_bytes;
    if (!read_rows(png_, info_ptr_, rows_.data())) return false;
    if (colour_to_grey)
      for (size_t y = 0; y < height; ++y)
        convert_row(rows_[y], RowLayout{3, false}, target, out + y * width, info_.width);
    return true;
  }

 private:
  FILE* file_;
  png_structp png_;
  png_infop info_ptr_;
  int color_type_ = 0;
  int bit_depth_ = 0;
  ImageInfo info_;
  std::vector<png_bytep> rows_;
  std::vector<uint8_t> scratch_;
};

}  // namespace

std::unique_ptr<ImageSource> open_png(const std::filesystem::path& file) {
  FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) return nullptr;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::fclose(f);
    return nullptr;
  }
  auto source = std::make_unique<PngSource>(f, png, info);
  if (!source->start()) return nullptr;
  return source;
}

}  // namespace slamperf::convert
