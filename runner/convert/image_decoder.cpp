#include "runner/convert/image_decoder.h"

#include <array>
#include <cstring>
#include <fstream>

#include "runner/common/error.h"
#include "runner/convert/image_codec_module.h"
#include "runner/convert/image_source.h"

namespace slamperf::convert {
namespace {

enum class FileKind { Missing, Png, Jpeg, Other, Unknown };

// By content, as imread picks its decoder; the extension does not matter.
FileKind sniff(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::error_code ec;
    return std::filesystem::is_regular_file(file, ec) ? FileKind::Unknown : FileKind::Missing;
  }
  std::array<unsigned char, 8> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  const auto n = static_cast<size_t>(in.gcount());
  auto starts = [&](const char* magic, size_t len) { return n >= len && std::memcmp(head.data(), magic, len) == 0; };
  if (starts("\x89PNG\r\n\x1a\n", 8)) return FileKind::Png;
  if (starts("\xff\xd8\xff", 3)) return FileKind::Jpeg;
  // What the codec module (OpenCV) reads besides: BMP, TIFF, PNM/PAM, PFM, Sun raster,
  // OpenEXR, WebP, JPEG 2000, Radiance HDR.
  if (starts("BM", 2) || starts("II*\0", 4) || starts("MM\0*", 4) || starts("\x59\xa6\x6a\x95", 4) ||
      starts("v/1\x01", 4) || starts("RIFF", 4) || starts("\0\0\0\x0cjP  ", 8) || starts("\xff\x4f\xff\x51", 4) ||
      starts("#?", 2) || (n >= 2 && head[0] == 'P' && std::strchr("1234567fF", head[1]) != nullptr && head[1] != 0))
    return FileKind::Other;
  return FileKind::Unknown;
}

std::string describe(const ImageInfo& info) {
  const char* depth = info.bits == 8 ? "8-bit" : info.bits == 16 ? "16-bit" : "non-integer";
  return std::string(depth) + " with " + std::to_string(info.channels) + " channel(s)";
}

bool accepts(const ImageInfo& info, dataset::PixelFormat format) {
  switch (format) {
    case dataset::PixelFormat::Rgb8:
    case dataset::PixelFormat::Grey8:
      return info.bits == 8 && (info.channels == 1 || info.channels == 3 || info.channels == 4);
    case dataset::PixelFormat::DepthU16:
      return info.bits == 16 && info.channels == 1;
    case dataset::PixelFormat::None:
      break;
  }
  return false;
}

}  // namespace

ImageSize decode_image(const std::filesystem::path& file, dataset::PixelFormat format,
                       ImageSize expected, const std::string& origin, std::vector<uint8_t>& pixels) {
  const std::string listed = origin.empty() ? "" : " (listed at " + origin + ")";
  const FileKind kind = sniff(file);
  if (kind == FileKind::Missing) throw UserError(file.string() + ": image not found" + listed);
  std::unique_ptr<ImageSource> source;
  if (kind == FileKind::Png) source = open_png(file);
  if (kind == FileKind::Jpeg) source = open_jpeg(file);
  if (kind == FileKind::Other) source = open_with_codec_module(file, listed);
  if (!source || source->info().width == 0 || source->info().height == 0)
    throw UserError(file.string() + ": unreadable or corrupt image" + listed);

  const ImageInfo& info = source->info();
  ImageSize size{info.width, info.height};
  if (expected.width != 0 && (size.width != expected.width || size.height != expected.height))
    throw UserError(file.string() + ": image is " + std::to_string(size.width) + "x" +
                    std::to_string(size.height) + ", expected " + std::to_string(expected.width) +
                    "x" + std::to_string(expected.height) + " like the sequence's first image" + listed);
  if (!accepts(info, format)) {
    const char* want = format == dataset::PixelFormat::DepthU16 ? "16-bit single-channel depth"
                       : format == dataset::PixelFormat::Grey8  ? "8-bit grey or colour"
                                                                : "8-bit colour or grey";
    throw UserError(file.string() + ": image is " + describe(info) + ", expected " + want + listed);
  }
  // Decoded straight into the caller's buffer, converted on the way.
  pixels.resize(static_cast<size_t>(size.width) * size.height * dataset::bytes_per_pixel(format));
  if (!source->read(format, pixels.data())) throw UserError(file.string() + ": unreadable or corrupt image" + listed);
  return size;
}

}  // namespace slamperf::convert
