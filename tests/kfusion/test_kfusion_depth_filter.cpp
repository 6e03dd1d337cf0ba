// kfusion-cpp's preprocessing (cpu/depth_filter.h): the vectorised filter over its padded image
// against SLAMBench's bilateral filter written plainly (clamped reads at the border, libm's
// expf, taps without depth skipped) and, bit for bit, against the same sums tap by tap with
// exp_negative; exp_negative (core/exp_negative.h) against expf; and raw_depth_max
// (core/raw_depth_max.h) against the plain scan.
#include "depth_filter.h"
#include "exp_negative.h"
#include "raw_depth_max.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace slamperf::test {
namespace {

using kfusion::kBilateralDelta;
using kfusion::kBilateralRadius;

// Distance between two finite floats in units in the last place.
double ulps(float a, float b) {
  return std::fabs(static_cast<double>(a) - static_cast<double>(b)) /
         static_cast<double>(std::nextafter(std::fabs(b), INFINITY) - std::fabs(b));
}

// core/raw_depth_max.h (kfusion-opencl's far bound) against the plain scan of the compute
// image's pixels, at every ratio, odd widths, padded strides, and with the largest value on the
// last pixel, the first, and on a pixel the compute image skips (which must not count).
TEST(RawDepthMax, MatchesThePlainScanAtEveryRatio) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> depth(0, 9000);
  for (int ratio = 1; ratio <= 4; ++ratio)
    for (int width : {1, 7, 16, 33, 320}) {
      const int height = 5, in_width = width * ratio + (ratio > 1 ? 1 : 0), stride = in_width + 3;
      std::vector<uint16_t> raw(static_cast<size_t>(stride) * static_cast<size_t>(height * ratio));
      for (uint16_t& v : raw) v = static_cast<uint16_t>(depth(rng));
      auto plain = [&] {
        uint16_t m = 0;
        for (int y = 0; y < height; ++y)
          for (int x = 0; x < width; ++x) m = std::max(m, raw[static_cast<size_t>(y * ratio * stride + x * ratio)]);
        return m;
      };
      EXPECT_EQ(kfusion::raw_depth_max(raw.data(), static_cast<size_t>(stride), ratio, width, height), plain())
          << "ratio " << ratio << " width " << width;
      const size_t last = static_cast<size_t>((height - 1) * ratio * stride + (width - 1) * ratio);
      raw[last] = 60000;
      EXPECT_EQ(kfusion::raw_depth_max(raw.data(), static_cast<size_t>(stride), ratio, width, height), 60000);
      raw[0] = 61000;
      EXPECT_EQ(kfusion::raw_depth_max(raw.data(), static_cast<size_t>(stride), ratio, width, height), 61000);
      if (ratio > 1) {  // a skipped pixel (odd column of a kept row) does not count
        raw[1] = 65000;
        EXPECT_EQ(kfusion::raw_depth_max(raw.data(), static_cast<size_t>(stride), ratio, width, height), 61000);
      }
    }
}

TEST(ExpNegative, WithinOneUlpOfExpfDownToMinus86) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> wide(-86.0f, 0.0f), narrow(-1.0f, 0.0f);
  double worst = 0;
  for (int i = 0; i < 1'000'000; ++i) {
    const float x = i % 2 ? wide(rng) : narrow(rng);  // narrow: the filter's usual range
    worst = std::max(worst, ulps(kfusion::exp_negative(x), std::exp(x)));
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_EQ(kfusion::exp_negative(0.0f), 1.0f);
  // Below -86 the argument is taken as -86: a tiny normal weight, never 0, NaN or subnormal.
  for (float x : {-86.5f, -100.0f, -1e30f, -INFINITY}) {
    EXPECT_EQ(kfusion::exp_negative(x), kfusion::exp_negative(-86.0f)) << x;
    EXPECT_TRUE(std::isnormal(kfusion::exp_negative(x))) << x;
  }
}

// SLAMBench's spatial weights: a Gaussian with gaussian_delta = 4 over the window's offsets.
std::array<float, 2 * kBilateralRadius + 1> spatial_weights() {
  std::array<float, 2 * kBilateralRadius + 1> g{};
  for (int i = 0; i <= 2 * kBilateralRadius; ++i) {
    const float x = static_cast<float>(i - kBilateralRadius);
    g[static_cast<size_t>(i)] = std::exp(-(x * x) / (2 * 4.0f * 4.0f));
  }
  return g;
}

// SLAMBench's bilateral filter, pixel by pixel.
std::vector<float> reference_filter(const std::vector<float>& metres, int W, int H) {
  const auto g = spatial_weights();
  std::vector<float> out(metres.size());
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float c = metres[static_cast<size_t>(y * W + x)];
      if (!(c > 0)) continue;  // out stays 0
      float sum = 0, t = 0;
      for (int dy = -kBilateralRadius; dy <= kBilateralRadius; ++dy)
        for (int dx = -kBilateralRadius; dx <= kBilateralRadius; ++dx) {
          const float v = metres[static_cast<size_t>(std::clamp(y + dy, 0, H - 1) * W + std::clamp(x + dx, 0, W - 1))];
          if (!(v > 0)) continue;
          const float d = v - c;
          const float w = g[dy + kBilateralRadius] * g[dx + kBilateralRadius] *
                          std::exp(-d * d / (2 * kBilateralDelta * kBilateralDelta));
          sum += w * v;
          t += w;
        }
      out[static_cast<size_t>(y * W + x)] = sum / t;
    }
  return out;
}

// A noisy slanted surface with an edge (a 0.5 m step), holes and an isolated pixel, read from a
// raw image twice as large (ratio 2) with a row stride wider than the image.
TEST(DepthFilter, MatchesSlamBenchFilterIncludingBordersHolesAndEdges) {
  for (const auto& [W, H] : {std::pair{37, 23}, std::pair{320, 240}, std::pair{5, 3}}) {
    const int ratio = 2;
    const size_t stride = static_cast<size_t>(W * ratio + 3);
    std::vector<uint16_t> raw(stride * static_cast<size_t>(H * ratio), 0);
    std::mt19937 rng(static_cast<unsigned>(W));
    std::normal_distribution<float> noise(0.0f, 0.01f);
    std::uniform_int_distribution<int> hole(0, 9);
    std::vector<float> metres(static_cast<size_t>(W * H));
    const float scale = 1.0f / 5000;  // TUM's 5000 units per metre
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        float z = 1.5f + 0.01f * static_cast<float>(x) + (x > W / 2 ? 0.5f : 0.0f) + noise(rng);
        if (hole(rng) == 0 || (x == 2 && y == 1)) z = 0;
        const uint16_t units = static_cast<uint16_t>(std::lround(z * 5000));
        raw[static_cast<size_t>(y * ratio) * stride + static_cast<size_t>(x * ratio)] = units;
        metres[static_cast<size_t>(y * W + x)] = static_cast<float>(units) * scale;
      }
    kfusion::DepthFilter filter({W, H});
    std::vector<float> out(metres.size(), -1.0f);
    const float max_depth = filter.run(raw.data(), stride, ratio, scale, out.data());
    EXPECT_EQ(max_depth, *std::max_element(metres.begin(), metres.end()));
    const std::vector<float> want = reference_filter(metres, W, H);
    int holes = 0;
    for (size_t p = 0; p < want.size(); ++p) {
      if (metres[p] == 0) {
        ++holes;
        EXPECT_EQ(out[p], 0.0f) << p;
        continue;
      }
      // expf and exp_negative differ by at most an ulp per tap: a few ulps of the mean.
      EXPECT_NEAR(out[p], want[p], 4e-6f * want[p]) << W << "x" << H << " pixel " << p % W << "," << p / W;
    }
    EXPECT_GT(holes, 0);
  }
}

// The filter weighs each pixel pair once (DepthFilter::kForward), from either side; that must
// give what every pixel's own 25 taps give, bit for bit: the same exp_negative() of the same
// square, the same products and sums in the same order. Heights over several bands of rows
// (and less than one), so bands' first rows (whose weights above come from rows computed
// again) and the image's borders are all checked.
std::vector<float> tap_by_tap(const std::vector<float>& metres, int W, int H) {
  const auto g = spatial_weights();
  const float inv_2ed2 = 1.0f / (2 * kBilateralDelta * kBilateralDelta);
  std::vector<float> out(metres.size());
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float c = metres[static_cast<size_t>(y * W + x)];
      float sum = 0, t = 0;
      for (int dy = -kBilateralRadius; dy <= kBilateralRadius; ++dy)
        for (int dx = -kBilateralRadius; dx <= kBilateralRadius; ++dx) {
          const float v = metres[static_cast<size_t>(std::clamp(y + dy, 0, H - 1) * W + std::clamp(x + dx, 0, W - 1))];
          const float d = v - c;
          const float weight = g[dy + kBilateralRadius] * g[dx + kBilateralRadius] * kfusion::exp_negative(-d * d * inv_2ed2);
          const float w = weight * (v > 0 ? 1.0f : 0.0f);
          sum += w * v;
          t += w;
        }
      out[static_cast<size_t>(y * W + x)] = c > 0 ? sum / t : 0.0f;
    }
  return out;
}

TEST(DepthFilter, EachPairWeighedOnceGivesTheTapByTapSumsBitForBit) {
  for (const auto& [W, H] : {std::pair{320, 240}, std::pair{41, 61}, std::pair{7, 2}, std::pair{19, 31}}) {
    std::mt19937 rng(static_cast<unsigned>(W * 1000 + H));
    std::uniform_real_distribution<float> depth(0.5f, 4.0f);
    std::uniform_int_distribution<int> kind(0, 19);
    std::vector<uint16_t> raw(static_cast<size_t>(W * H));
    std::vector<float> metres(raw.size());
    const float scale = 1.0f / 1000;
    float z = 2.0f;
    for (size_t p = 0; p < raw.size(); ++p) {
      const int k = kind(rng);
      z = k == 0 ? depth(rng) : z + 0.002f * static_cast<float>(k - 10);  // jumps and slopes
      z = std::clamp(z, 0.3f, 6.0f);
      raw[p] = k == 1 ? 0 : static_cast<uint16_t>(std::lround(z * 1000));  // and holes
      metres[p] = static_cast<float>(raw[p]) * scale;
    }
    kfusion::DepthFilter filter({W, H});
    std::vector<float> out(metres.size(), -1.0f);
    filter.run(raw.data(), static_cast<size_t>(W), 1, scale, out.data());
    const std::vector<float> want = tap_by_tap(metres, W, H);
    size_t differ = 0;
    for (size_t p = 0; p < want.size(); ++p)
      if (std::memcmp(&out[p], &want[p], sizeof(float)) != 0 && ++differ <= 3)
        ADD_FAILURE() << W << "x" << H << " pixel " << p % static_cast<size_t>(W) << "," << p / static_cast<size_t>(W)
                      << ": " << out[p] << " against " << want[p];
    EXPECT_EQ(differ, 0u) << W << "x" << H;
  }
}

}  // namespace
}  // namespace slamperf::test
