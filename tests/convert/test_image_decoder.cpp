// The runner's own PNG/JPEG decoding and the codec module against OpenCV's imread +
// cvtColor (what converted sequences were decoded with before): the same pixels to the bit for
// every PNG colour type and bit depth, interlacing, transparency, JPEG grey/colour/CMYK, BMP
// and TIFF, and the same accept/reject decisions.
#include <gtest/gtest.h>
#include <jpeglib.h>
#include <png.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>

#include "runner/convert/image_decoder.h"
#include "runner/convert/pixel_rows.h"
#include "tests/convert/convert_test_helpers.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using slamperf::dataset::PixelFormat;
using namespace slamperf::convert;
using namespace slamperf::convert::test;

namespace {

constexpr int kWidth = 37, kHeight = 23;  // odd sizes: partial JPEG blocks, odd row strides

// What the converter produced when it decoded through OpenCV.
std::optional<std::vector<uint8_t>> opencv_pixels(const fs::path& file, PixelFormat format) {
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) return std::nullopt;
  const int ch = image.channels();
  cv::Mat out;
  if (format == PixelFormat::Rgb8)
    cv::cvtColor(image, out, ch == 1 ? cv::COLOR_GRAY2RGB : ch == 3 ? cv::COLOR_BGR2RGB : cv::COLOR_BGRA2RGB);
  else if (format == PixelFormat::Grey8 && ch != 1)
    cv::cvtColor(image, out, ch == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  else
    out = image.clone();
  return std::vector<uint8_t>(out.data, out.data + out.total() * out.elemSize());
}

std::vector<uint8_t> ours(const fs::path& file, PixelFormat format) {
  std::vector<uint8_t> pixels;
  decode_image(file, format, {}, "", pixels);
  return pixels;
}

void expect_same_as_opencv(const fs::path& file, PixelFormat format) {
  const auto reference = opencv_pixels(file, format);
  ASSERT_TRUE(reference.has_value()) << file;
  EXPECT_TRUE(ours(file, format) == *reference) << file << " as format " << static_cast<int>(format);
}

cv::Mat noise_image(int type, uint32_t seed) {
  cv::Mat m(kHeight, kWidth, type);
  std::mt19937 rng(seed);
  if (m.depth() == CV_16U) {
    for (auto it = m.begin<uint16_t>(); it != m.end<uint16_t>(); ++it) *it = static_cast<uint16_t>(rng());
  } else {
    for (size_t i = 0; i < m.total() * m.elemSize(); ++i) m.data[i] = static_cast<uint8_t>(rng());
  }
  return m;
}

// Smooth colours: what JPEG compresses without clipping everything to noise.
cv::Mat gradient_image(int type) {
  cv::Mat m(kHeight, kWidth, type);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      for (int c = 0; c < m.channels(); ++c) m.ptr<uint8_t>(y)[x * m.channels() + c] = static_cast<uint8_t>(x * 6 + y * 3 * c + 40 * c);
  return m;
}

struct PngSpec {
  int bit_depth = 8;
  int color_type = PNG_COLOR_TYPE_RGB;
  bool interlaced = false;
  bool transparency = false;  // a tRNS chunk
};

// PNG layouts OpenCV's imwrite never writes (palette, 1/2/4-bit grey, Adam7, tRNS), by libpng.
void write_png(const fs::path& file, const PngSpec& spec, uint32_t seed) {
  FILE* f = std::fopen(file.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, kWidth, kHeight, spec.bit_depth, spec.color_type,
               spec.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  std::mt19937 rng(seed);
  const size_t entries = std::min<size_t>(16, size_t{1} << spec.bit_depth);
  std::vector<png_color> palette(entries);
  std::vector<png_byte> alphas(entries);
  for (size_t i = 0; i < palette.size(); ++i) {
    palette[i] = {static_cast<png_byte>(rng()), static_cast<png_byte>(rng()), static_cast<png_byte>(rng())};
    alphas[i] = static_cast<png_byte>(rng());
  }
  if (spec.color_type == PNG_COLOR_TYPE_PALETTE) png_set_PLTE(png, info, palette.data(), static_cast<int>(entries));
  if (spec.transparency) {
    png_color_16 colour{0, 3, 5, 7, 1};
    png_set_tRNS(png, info, alphas.data(), spec.color_type == PNG_COLOR_TYPE_PALETTE ? static_cast<int>(entries) : 0, &colour);
  }
  png_write_info(png, info);
  const int channels = spec.color_type == PNG_COLOR_TYPE_RGB         ? 3
                       : spec.color_type == PNG_COLOR_TYPE_RGB_ALPHA  ? 4
                       : spec.color_type == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                                                                      : 1;
  const size_t row_bytes = (static_cast<size_t>(kWidth) * channels * spec.bit_depth + 7) / 8;
  std::vector<png_byte> image(row_bytes * kHeight);
  for (auto& b : image) b = static_cast<png_byte>(rng());
  if (spec.color_type == PNG_COLOR_TYPE_PALETTE && spec.bit_depth == 8)
    for (auto& b : image) b &= 15;  // indices within the palette (lower depths cannot exceed it)
  std::vector<png_bytep> rows(kHeight);
  for (int y = 0; y < kHeight; ++y) rows[static_cast<size_t>(y)] = image.data() + static_cast<size_t>(y) * row_bytes;
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

// A four-component (CMYK) JPEG, which imwrite cannot write.
void write_cmyk_jpeg(const fs::path& file) {
  FILE* f = std::fopen(file.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  jpeg_compress_struct info{};
  jpeg_error_mgr err{};
  info.err = jpeg_std_error(&err);
  jpeg_create_compress(&info);
  jpeg_stdio_dest(&info, f);
  info.image_width = kWidth, info.image_height = kHeight;
  info.input_components = 4, info.in_color_space = JCS_CMYK;
  jpeg_set_defaults(&info);
  jpeg_start_compress(&info, TRUE);
  std::vector<JSAMPLE> row(static_cast<size_t>(kWidth) * 4);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x)
      for (int c = 0; c < 4; ++c) row[static_cast<size_t>(x * 4 + c)] = static_cast<JSAMPLE>(x * 5 + y * (c + 1) * 7 + c * 50);
    JSAMPROW p = row.data();
    jpeg_write_scanlines(&info, &p, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  std::fclose(f);
}

}  // namespace

TEST(ImageDecoder, PngWrittenByOpenCvDecodesToOpenCvsPixels) {
  slamperf::test::TempDir tmp;
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4}) {
    const fs::path file = tmp / ("c" + std::to_string(type) + ".png");
    ASSERT_TRUE(cv::imwrite(file.string(), noise_image(type, static_cast<uint32_t>(type))));
    expect_same_as_opencv(file, PixelFormat::Rgb8);
    expect_same_as_opencv(file, PixelFormat::Grey8);
  }
  const fs::path depth = tmp / "depth.png";
  ASSERT_TRUE(cv::imwrite(depth.string(), noise_image(CV_16UC1, 7)));
  expect_same_as_opencv(depth, PixelFormat::DepthU16);
}

TEST(ImageDecoder, EveryPngLayoutDecodesToOpenCvsPixels) {
  slamperf::test::TempDir tmp;
  const std::vector<PngSpec> specs = {
      {8, PNG_COLOR_TYPE_RGB, true, false},          {8, PNG_COLOR_TYPE_RGB, false, true},
      {8, PNG_COLOR_TYPE_PALETTE, false, false},     {4, PNG_COLOR_TYPE_PALETTE, false, true},
      {1, PNG_COLOR_TYPE_PALETTE, true, false},      {2, PNG_COLOR_TYPE_GRAY, false, false},
      {4, PNG_COLOR_TYPE_GRAY, true, true},          {8, PNG_COLOR_TYPE_GRAY, false, true},
      {8, PNG_COLOR_TYPE_GRAY_ALPHA, false, false},  {8, PNG_COLOR_TYPE_RGB_ALPHA, true, false}};
  uint32_t seed = 1;
  for (const PngSpec& spec : specs) {
    const fs::path file = tmp / ("p" + std::to_string(seed) + ".png");
    write_png(file, spec, seed++);
    SCOPED_TRACE("bit depth " + std::to_string(spec.bit_depth) + ", colour type " + std::to_string(spec.color_type));
    expect_same_as_opencv(file, PixelFormat::Rgb8);
    expect_same_as_opencv(file, PixelFormat::Grey8);
  }
  const fs::path depth = tmp / "depth_adam7.png";
  write_png(depth, {16, PNG_COLOR_TYPE_GRAY, true, true}, 99);
  expect_same_as_opencv(depth, PixelFormat::DepthU16);
}

TEST(ImageDecoder, JpegGreyColourAndCmykDecodeToOpenCvsPixels) {
  slamperf::test::TempDir tmp;
  for (int type : {CV_8UC1, CV_8UC3}) {
    const fs::path file = tmp / ("j" + std::to_string(type) + ".jpg");
    ASSERT_TRUE(cv::imwrite(file.string(), gradient_image(type), {cv::IMWRITE_JPEG_QUALITY, 85}));
    expect_same_as_opencv(file, PixelFormat::Rgb8);
    expect_same_as_opencv(file, PixelFormat::Grey8);
  }
  const fs::path cmyk = tmp / "cmyk.jpg";
  write_cmyk_jpeg(cmyk);
  expect_same_as_opencv(cmyk, PixelFormat::Rgb8);
  expect_same_as_opencv(cmyk, PixelFormat::Grey8);
}

TEST(ImageDecoder, BmpAndTiffGoThroughTheCodecModule) {
  slamperf::test::TempDir tmp;
  const fs::path bmp = tmp / "c.bmp", tiff = tmp / "d.tif";
  ASSERT_TRUE(cv::imwrite(bmp.string(), noise_image(CV_8UC3, 3)));
  ASSERT_TRUE(cv::imwrite(tiff.string(), noise_image(CV_16UC1, 4)));
  expect_same_as_opencv(bmp, PixelFormat::Rgb8);
  expect_same_as_opencv(bmp, PixelFormat::Grey8);
  expect_same_as_opencv(tiff, PixelFormat::DepthU16);
}

TEST(ImageDecoder, RejectsWhatOpenCvRejectedWithTheSameMessages) {
  slamperf::test::TempDir tmp;
  const fs::path rgb16 = tmp / "rgb16.png", grey = tmp / "grey.png", truncated = tmp / "truncated.png";
  write_png(rgb16, {16, PNG_COLOR_TYPE_RGB, false, false}, 5);
  EXPECT_EQ(error_of([&] { ours(rgb16, PixelFormat::Rgb8); }),
            rgb16.string() + ": image is 16-bit with 3 channel(s), expected 8-bit colour or grey");
  write_png(grey, {8, PNG_COLOR_TYPE_GRAY, false, false}, 6);
  EXPECT_EQ(error_of([&] { ours(grey, PixelFormat::DepthU16); }),
            grey.string() + ": image is 8-bit with 1 channel(s), expected 16-bit single-channel depth");
  // Cut inside the image data: libpng's error, reported as a corrupt file.
  std::string bytes;
  {
    std::ifstream in(grey, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  write_text(truncated, bytes.substr(0, bytes.size() / 2));
  EXPECT_FALSE(opencv_pixels(truncated, PixelFormat::Grey8).has_value());
  std::vector<uint8_t> pixels;
  EXPECT_EQ(error_of([&] { decode_image(truncated, PixelFormat::Grey8, {}, "list:3", pixels); }),
            truncated.string() + ": unreadable or corrupt image (listed at list:3)");
  EXPECT_EQ(error_of([&] { ours(tmp / "none.png", PixelFormat::Grey8); }), (tmp / "none.png").string() + ": image not found");
}

TEST(ImageDecoder, TruncatedJpegIsKeptAsOpenCvKeptIt) {
  slamperf::test::TempDir tmp;
  const fs::path whole = tmp / "whole.jpg", cut = tmp / "cut.jpg";
  ASSERT_TRUE(cv::imwrite(whole.string(), gradient_image(CV_8UC3)));
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  write_text(cut, bytes.substr(0, bytes.size() * 3 / 4));
  expect_same_as_opencv(cut, PixelFormat::Rgb8);
}

TEST(PixelRows, GreyFromColourIsOpenCvsFixedPointFormula) {
  // Every (r, g, b) on a coarse lattice plus the extremes, against cvtColor.
  std::vector<uint8_t> rgb;
  for (int r = 0; r < 256; r += 15)
    for (int g = 0; g < 256; g += 17)
      for (int b = 0; b < 256; b += 5) rgb.insert(rgb.end(), {uint8_t(r), uint8_t(g), uint8_t(b)});
  rgb.insert(rgb.end(), {255, 255, 255, 0, 0, 0});
  const auto n = static_cast<uint32_t>(rgb.size() / 3);
  std::vector<uint8_t> grey(n);
  convert_row(rgb.data(), RowLayout{3, false}, PixelFormat::Grey8, grey.data(), n);
  cv::Mat expected;
  cv::cvtColor(cv::Mat(1, static_cast<int>(n), CV_8UC3, rgb.data()), expected, cv::COLOR_RGB2GRAY);
  EXPECT_TRUE(std::equal(grey.begin(), grey.end(), expected.data));
}
