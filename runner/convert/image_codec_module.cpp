#include "convert/image_codec_module.h"

#include <dlfcn.h>

#include <algorithm>
#include <mutex>

#include "common/error.h"
#include "convert/image_codec_module_abi.h"
#include "convert/pixel_rows.h"

namespace fs = std::filesystem;

namespace slamperf::convert {
namespace {

using DecodeFn = int (*)(const char*, slamperf_decoded_image*);
using ReleaseFn = void (*)(slamperf_decoded_image*);

struct Module {
  fs::path file;
  std::string error;  // why it could not be loaded, empty when loaded
  DecodeFn decode = nullptr;
  ReleaseFn release = nullptr;
};

const Module& module() {
  static Module m;
  static std::once_flag once;
  std::call_once(once, [] {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    m.file = exe.parent_path().parent_path() / SLAMPERF_INSTALL_LIBDIR / "slamperf" / SLAMPERF_IMAGE_CODEC_MODULE_FILE;
    // Never unloaded: OpenCV keeps threads and static state alive until exit.
    void* handle = dlopen(m.file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      m.error = why ? why : "cannot be loaded";
      return;
    }
    m.decode = reinterpret_cast<DecodeFn>(dlsym(handle, "slamperf_codec_decode"));
    m.release = reinterpret_cast<ReleaseFn>(dlsym(handle, "slamperf_codec_release"));
    if (!m.decode || !m.release) m.error = m.file.string() + ": not a slamperf codec module";
  });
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
