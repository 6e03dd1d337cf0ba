#include "rotated_brief.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace slamperf::sparse_orb {
namespace {

struct TestPair {
  int8_t x1, y1, x2, y2;
};

// Approximately normal (Irwin-Hall of 12 uniforms) from a 32-bit LCG, in exact arithmetic up to
// the final rounding, so every platform draws the same pattern.
class PatternDraw {
 public:
  int next() {
    uint32_t sum = 0;
    for (int i = 0; i < 12; ++i) {
      state_ = state_ * 1664525u + 1013904223u;
      sum += state_ >> 16;  // 16 uniform bits
    }
    const double gauss = static_cast<double>(sum) / 65536.0 - 6.0;
    return static_cast<int>(std::lround(gauss * kPatchSize / 5.0));
  }

 private:
  uint32_t state_ = 0x2545F491u;
};

std::array<TestPair, 256> make_pattern() {
  std::array<TestPair, 256> pattern{};
  PatternDraw draw;
  const auto inside = [](int x, int y) { return x * x + y * y <= kPatchRadius * kPatchRadius; };
  for (TestPair& p : pattern) {
    for (;;) {
      const int x1 = draw.next(), y1 = draw.next(), x2 = draw.next(), y2 = draw.next();
      if (!inside(x1, y1) || !inside(x2, y2) || (x1 == x2 && y1 == y2)) continue;
      p = {static_cast<int8_t>(x1), static_cast<int8_t>(y1), static_cast<int8_t>(x2), static_cast<int8_t>(y2)};
      break;
    }
  }
  return pattern;
}

const std::array<TestPair, 256>& pattern() {
  static const std::array<TestPair, 256> p = make_pattern();
  return p;
}

// Half-width of the circular patch on each row.
std::array<int, kPatchRadius + 1> make_row_extent() {
  std::array<int, kPatchRadius + 1> u{};
  for (int v = 0; v <= kPatchRadius; ++v)
    u[static_cast<size_t>(v)] = static_cast<int>(std::floor(std::sqrt(double(kPatchRadius * kPatchRadius - v * v))));
  return u;
}

}  // namespace

float intensity_centroid_angle(const cv::Mat& image, int x, int y) {
  static const std::array<int, kPatchRadius + 1> extent = make_row_extent();
  const uint8_t* centre = image.ptr<uint8_t>(y) + x;
  const std::ptrdiff_t step = static_cast<std::ptrdiff_t>(image.step1());
  int64_t m10 = 0, m01 = 0;
  for (int u = -kPatchRadius; u <= kPatchRadius; ++u) m10 += u * centre[u];
  for (int v = 1; v <= kPatchRadius; ++v) {
    const uint8_t* below = centre + v * step;
    const uint8_t* above = centre - v * step;
    int64_t row_sum_diff = 0;
    const int d = extent[static_cast<size_t>(v)];
    for (int u = -d; u <= d; ++u) {
      row_sum_diff += below[u] - above[u];
      m10 += u * (below[u] + above[u]);
    }
    m01 += v * row_sum_diff;
  }
  float deg = static_cast<float>(std::atan2(static_cast<double>(m01), static_cast<double>(m10)) * 180.0 /
                                 std::numbers::pi);
  if (deg < 0) deg += 360.f;
  if (deg >= 360.f) deg -= 360.f;
  return deg;
}

void rotated_brief(const cv::Mat& image, int x, int y, float angle_deg, Descriptor& out) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
  const uint8_t* centre = image.ptr<uint8_t>(y) + x;
  const int step = static_cast<int>(image.step1());
  // Rounding half away from zero by hand: std::lround is a library call per test point.
  const auto nearest = [](float v) { return static_cast<int>(v + (v >= 0 ? 0.5f : -0.5f)); };
  const auto at = [&](int px, int py) {
    const float fx = static_cast<float>(px), fy = static_cast<float>(py);
    return centre[nearest(s * fx + c * fy) * step + nearest(c * fx - s * fy)];
  };
  const auto& tests = pattern();
  for (size_t byte = 0; byte < out.size(); ++byte) {
    uint8_t bits = 0;
    for (size_t bit = 0; bit < 8; ++bit) {
      const TestPair& t = tests[byte * 8 + bit];
      if (at(t.x1, t.y1) < at(t.x2, t.y2)) bits = static_cast<uint8_t>(bits | (1u << bit));
    }
    out[byte] = bits;
  }
}

}  // namespace slamperf::sparse_orb
