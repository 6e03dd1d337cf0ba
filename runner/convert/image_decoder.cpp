#include "convert/image_decoder.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace slamperf::convert {
namespace {

std::string describe(const cv::Mat& m) {
  const char* depth = m.depth() == CV_8U ? "8-bit" : m.depth() == CV_16U ? "16-bit" : "non-integer";
  return std::string(depth) + " with " + std::to_string(m.channels()) + " channel(s)";
}

}  // namespace

ImageSize decode_image(const std::filesystem::path& file, dataset::PixelFormat format,
                       ImageSize expected, const std::string& origin, std::vector<uint8_t>& pixels) {
  const std::string listed = origin.empty() ? "" : " (listed at " + origin + ")";
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    std::error_code ec;
    bool exists = std::filesystem::is_regular_file(file, ec);
    throw UserError(file.string() + ": " + (exists ? "unreadable or corrupt image" : "image not found") +
                    listed);
  }
  ImageSize size{static_cast<uint32_t>(image.cols), static_cast<uint32_t>(image.rows)};
  if (expected.width != 0 && (size.width != expected.width || size.height != expected.height))
    throw UserError(file.string() + ": image is " + std::to_string(size.width) + "x" +
                    std::to_string(size.height) + ", expected " + std::to_string(expected.width) +
                    "x" + std::to_string(expected.height) + " like the sequence's first image" + listed);

  const int channels = image.channels();
  int target_type = 0;
  int conversion = -1;  // cv::COLOR_* or -1 for a plain copy
  bool ok = false;
  switch (format) {
    case dataset::PixelFormat::Rgb8:
      target_type = CV_8UC3;
      ok = image.depth() == CV_8U && (channels == 1 || channels == 3 || channels == 4);
      conversion = channels == 1 ? cv::COLOR_GRAY2RGB : channels == 3 ? cv::COLOR_BGR2RGB : cv::COLOR_BGRA2RGB;
      break;
    case dataset::PixelFormat::Grey8:
      target_type = CV_8UC1;
      ok = image.depth() == CV_8U && (channels == 1 || channels == 3 || channels == 4);
      conversion = channels == 1 ? -1 : channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY;
      break;
    case dataset::PixelFormat::DepthU16:
      target_type = CV_16UC1;
      ok = image.depth() == CV_16U && channels == 1;
      break;
    case dataset::PixelFormat::None:
      break;
  }
  if (!ok) {
    const char* want = format == dataset::PixelFormat::DepthU16 ? "16-bit single-channel depth"
                       : format == dataset::PixelFormat::Grey8  ? "8-bit grey or colour"
                                                                : "8-bit colour or grey";
    throw UserError(file.string() + ": image is " + describe(image) + ", expected " + want + listed);
  }
  pixels.resize(static_cast<size_t>(size.width) * size.height * dataset::bytes_per_pixel(format));
  // Decode straight into the caller's buffer: no extra copy for the conversion.
  cv::Mat out(image.rows, image.cols, target_type, pixels.data());
  if (conversion >= 0)
    cv::cvtColor(image, out, conversion);
  else
    image.copyTo(out);
  SLAMPERF_CHECK(out.data == pixels.data());  // OpenCV wrote in place, did not reallocate
  return size;
}

}  // namespace slamperf::convert
