#include "gaussian_blur.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace slamperf::sparse_orb {
namespace {

using U16x8 = uint16_t __attribute__((vector_size(16)));
using U8x8 = uint8_t __attribute__((vector_size(8)));

U16x8 load_u8x8(const uint8_t* p) {
  U8x8 v;
  std::memcpy(&v, p, sizeof v);
  return __builtin_convertvector(v, U16x8);
}

// Index i reflected into [0, n) without repeating the edge: cv::borderInterpolate's
// BORDER_REFLECT_101, kept inline because it runs for every tap near a border.
int reflect101(int i, int n) {
  if (n == 1) return 0;
  while (i < 0 || i >= n) i = i < 0 ? -i : 2 * n - 2 - i;
  return i;
}

}  // namespace

const std::array<int, 7>& gaussian7_weights() {
  // A blurred 255 line's rows come out as 255 w / 256 rounded, which is w for w < 128.
  static const std::array<int, 7> weights = [] {
    cv::Mat line(9, 15, CV_8UC1, cv::Scalar(0));
    line.col(7).setTo(255);
    cv::Mat blurred;
    cv::GaussianBlur(line, blurred, cv::Size(7, 7), 2, 2, cv::BORDER_REFLECT_101);
    std::array<int, 7> w{};
    int sum = 0;
    for (int i = 0; i < 7; ++i) sum += w[static_cast<size_t>(i)] = blurred.at<uint8_t>(4, 4 + i);
    if (sum != 256) throw std::runtime_error("sparse-orb: OpenCV's Gaussian weights do not sum to 256");
    return w;
  }();
  return weights;
}

void Gaussian7::apply(const cv::Mat& src, cv::Mat& dst) {
  if (src.type() != CV_8UC1 || src.data == dst.data)
    throw std::invalid_argument("Gaussian7: needs a grey image and another output");
  const int cols = src.cols, rows = src.rows;
  dst.create(src.size(), CV_8UC1);
  rows_.resize(static_cast<size_t>(cols) * static_cast<size_t>(rows));
  const std::array<int, 7>& wa = gaussian7_weights();
  uint16_t w[7];
  for (size_t i = 0; i < 7; ++i) w[i] = static_cast<uint16_t>(wa[i]);

  // Rows: sum w_i p_i <= 256 * 255 fits 16 bits; 8 pixels a step in 16-bit lanes.
  for (int y = 0; y < rows; ++y) {
    const uint8_t* s = src.ptr<uint8_t>(y);
    uint16_t* t = rows_.data() + static_cast<size_t>(y) * static_cast<size_t>(cols);
    const auto reflected = [&](int x) {
      unsigned sum = 0;
      for (int i = 0; i < 7; ++i) sum += w[i] * unsigned{s[reflect101(x + i - 3, cols)]};
      t[x] = static_cast<uint16_t>(sum);
    };
    int x = 0;
    for (; x < std::min(3, cols); ++x) reflected(x);
    for (; x + 8 + 3 <= cols; x += 8) {
      U16x8 sum = U16x8{} ;
      for (int i = 0; i < 7; ++i) sum += w[i] * load_u8x8(s + x + i - 3);
      std::memcpy(t + x, &sum, sizeof sum);
    }
    for (; x < cols; ++x) reflected(x);
  }

  // Columns: sum w_j t_j needs 24 bits. With t = 256 a + b it is 256 A + B (A = sum w a,
  // B = sum w b, both within 16 bits), and OpenCV's rounding (sum + 2^15) >> 16 equals
  // (A + (B >> 8) + 128) >> 8, where a sum past 16 bits can only mean 255 (saturated).
  for (int y = 0; y < rows; ++y) {
    const uint16_t* r[7];
    for (int j = 0; j < 7; ++j)
      r[j] = rows_.data() + static_cast<size_t>(reflect101(y + j - 3, rows)) * static_cast<size_t>(cols);
    uint8_t* d = dst.ptr<uint8_t>(y);
    int x = 0;
    for (; x + 8 <= cols; x += 8) {
      U16x8 a = U16x8{}, b = U16x8{};
      for (int j = 0; j < 7; ++j) {
        U16x8 v;
        std::memcpy(&v, r[j] + x, sizeof v);
        a += w[j] * (v >> 8);
        b += w[j] * (v & 0xff);
      }
      const U16x8 add = (b >> 8) + 128;
      U16x8 total = a + add;
      total = total < a ? U16x8{} + 0xffff : total;  // saturated
      const U8x8 out = __builtin_convertvector(total >> 8, U8x8);
      std::memcpy(d + x, &out, sizeof out);
    }
    for (; x < cols; ++x) {
      uint32_t sum = 0;
      for (int j = 0; j < 7; ++j) sum += uint32_t{w[j]} * r[j][x];
      d[x] = static_cast<uint8_t>(std::min<uint32_t>(255, (sum + 32768u) >> 16));
    }
  }
}

}  // namespace slamperf::sparse_orb
