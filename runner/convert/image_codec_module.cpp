#include "runner/convert/image_codec_module.h"

#include <dlfcn.h>

#include <algorithm>

#include "runner/common/error.h"
#include "runner/common/runtime_module.h"
#include "runner/convert/image_codec_module_abi.h"
#include "runner/convert/pixel_rows.h"

namespace fs = std::filesystem;

namespace slamperf::convert {
namespace {

using DecodeFn = int (*)(const char*, slamperf_decoded_image*);
using ReleaseFn = void (*)(slamperf_decoded_image*);

struct Module {
  RuntimeModule loaded;
  std::string error;  // why it cannot be used, empty when it can
  DecodeFn decode = nullptr;
  ReleaseFn release = nullptr;
};

const Module& module() {
  static const Module m = [] {
    Module r;
    r.loaded = open_runtime_module(SLAMPERF_IMAGE_CODEC_MODULE_FILE);
    r.error = r.loaded.error;
    if (!r.loaded.handle) return r;
    r.decode = reinterpret_cast<DecodeFn>(dlsym(r.loaded.handle, "slamperf_codec_decode"));
    r.release = reinterpret_cast<ReleaseFn>(dlsym(r.loaded.handle, "slamperf_codec_release"));
    if (!r.decode || !r.release) r.error = r.loaded.file.string() + ": not a slamperf codec module";
    return r;
  }();
  return m;
}

class ModuleSource final : public ImageSource {
 public:
  ModuleSource(const Module& m, const slamperf_decoded_image& image) : module_(m), image_(image) {
    info_ = ImageInfo{image.width, image.height, image.bits, image.channels};
  }
  ~ModuleSource() override { module_.release(&image_); }
  ModuleSource(const ModuleSource&) = delete;
  ModuleSource& operator=(const ModuleSource&) = delete;

  const ImageInfo& info() const override { return info_; }

  bool read(dataset::PixelFormat target, uint8_t* out) override {
    const size_t out_row = static_cast<size_t>(info_.width) * dataset::bytes_per_pixel(target);
    for (uint32_t y = 0; y < info_.height; ++y) {
      const uint8_t* src = image_.data + y * image_.step;
      if (target == dataset::PixelFormat::DepthU16)
        std::copy(src, src + out_row, out + y * out_row);
      else
        convert_row(src, RowLayout{info_.channels, true}, target, out + y * out_row, info_.width);
    }
    return true;
  }

 private:
  const Module& module_;
  slamperf_decoded_image image_;
  ImageInfo info_;
};

}  // namespace

std::unique_ptr<ImageSource> open_with_codec_module(const fs::path& file, const std::string& listed) {
  const Module& m = module();
  if (!m.error.empty())
    throw UserError(file.string() + ": only PNG and JPEG images are decoded without the optional codec module (" +
                    m.error + "); convert the images to PNG" + listed);
  slamperf_decoded_image image{};
  if (m.decode(file.c_str(), &image) != 0) return nullptr;
  return std::make_unique<ModuleSource>(m, image);
}

}  // namespace slamperf::convert
