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

// The pattern's points as floats, both points of test i at 2i and 2i + 1, for the rotation's
// lane loop.
struct PatternPoints {
  std::array<float, 512> x, y;
};

const PatternPoints& pattern_points() {
  static const PatternPoints points = [] {
    PatternPoints p{};
    const std::array<TestPair, 256> tests = make_pattern();
    for (size_t i = 0; i < tests.size(); ++i) {
      p.x[2 * i] = tests[i].x1;
      p.y[2 * i] = tests[i].y1;
      p.x[2 * i + 1] = tests[i].x2;
      p.y[2 * i + 1] = tests[i].y2;
    }
    return p;
  }();
  return points;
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
  // Every test point's offset first, in a loop without calls or branches that vectorises;
  // rounding half away from zero by hand (std::lround is a library call).
  const PatternPoints& p = pattern_points();
  std::array<int, 512> offset;
  for (size_t i = 0; i < offset.size(); ++i) {
    const float row = s * p.x[i] + c * p.y[i], col = c * p.x[i] - s * p.y[i];
    offset[i] = static_cast<int>(row + (row >= 0 ? 0.5f : -0.5f)) * step +
                static_cast<int>(col + (col >= 0 ? 0.5f : -0.5f));
  }
  for (size_t byte = 0; byte < out.size(); ++byte) {
    unsigned bits = 0;
    for (size_t bit = 0; bit < 8; ++bit) {
      const size_t i = 2 * (byte * 8 + bit);
      bits |= static_cast<unsigned>(centre[offset[i]] < centre[offset[i + 1]]) << bit;
    }
    out[byte] = static_cast<uint8_t>(bits);
  }
}

std::vector<cv::Point> brief_pattern() {
  const PatternPoints& p = pattern_points();
  std::vector<cv::Point> points;
  for (size_t i = 0; i < p.x.size(); ++i) points.emplace_back(static_cast<int>(p.x[i]), static_cast<int>(p.y[i]));
  return points;
}

}  // namespace slamperf::sparse_orb
