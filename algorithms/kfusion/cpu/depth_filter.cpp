#include "depth_filter.h"

#include "exp_negative.h"
#include "simd_clones.h"

#include <omp.h>

#include <algorithm>
#include <cstring>

namespace slamperf::kfusion {

namespace {

constexpr int kR = kBilateralRadius;
constexpr int kTaps = 2 * kR + 1;
constexpr int kWindow = kTaps * kTaps;
constexpr int kCentre = kWindow / 2;
constexpr int kBandRows = 30;  // rows per work item; each band computes the kR rows of weights above it again

// The window's taps, row by row, as offsets; tap i's mirror is kWindow - 1 - i.
constexpr int tap_dy(int i) { return i / kTaps - kR; }
constexpr int tap_dx(int i) { return i % kTaps - kR; }

// The range weights exp(-d^2 / (2 e_d^2)), d = v(q + f) - v(q), of one padded row for the
// forward offsets f (taps after the centre), each over the columns q its two uses read: q = p
// (pixel p, tap f) and q = p - f (pixel p, the mirror tap -f, whose d is the negation: the
// same square, so the same weight bit for bit). `row` is the row's column 0 in the padded
// image, `weights` the row's kForward arrays of padded_width floats, column q at q + kR.
KFUSION_SIMD_CLONES
void range_weights_row(const float* __restrict row, int padded_width, int width, float* __restrict weights) {
  const float inv_2ed2 = 1.0f / (2 * kBilateralDelta * kBilateralDelta);
#pragma GCC unroll 12
  for (int f = 0; f < DepthFilter::kForward; ++f) {
    const int dy = tap_dy(kCentre + 1 + f), dx = tap_dx(kCentre + 1 + f);
    const float* __restrict other = row + dy * padded_width + dx;
    float* __restrict out = weights + f * padded_width + kR;
    const int lo = dx >= 0 ? -dx : 0, hi = dx >= 0 ? width : width - dx;
#pragma omp simd
    for (int q = lo; q < hi; ++q) {
      const float d = other[q] - row[q];
      out[q] = exp_negative(-d * d * inv_2ed2);
    }
  }
}

// One row of the filter from the range weights of its row and the kR rows above it (`tap`:
// per tap the weights' column 0 for this row's pixels). A tap without depth gets weight 0
// (adding 0 leaves the sums exactly as skipping it would), and the taps are added in the same
// order for every pixel: SLAMBench's sums, each weight as exp_negative() gives it.
KFUSION_SIMD_CLONES
void filter_row(const float* __restrict centre, int padded_width, int width, const float* __restrict gaussian,
                const float* const* __restrict tap, float* __restrict out) {
#pragma omp simd
  for (int x = 0; x < width; ++x) {
    const float c = centre[x];
    float sum = 0, t = 0;
    // Unrolled before the vectoriser runs: the loop it vectorises is the one over x.
#pragma GCC unroll 25
    for (int i = 0; i < kWindow; ++i) {
      const float v = centre[tap_dy(i) * padded_width + tap_dx(i) + x];
      const float weight = gaussian[tap_dy(i) + kR] * gaussian[tap_dx(i) + kR] * tap[i][x];
      // A factor, not a select: GCC would move the weight's computation under a branch.
      const float w = weight * (v > 0 ? 1.0f : 0.0f);
      sum += w * v;
      t += w;
    }
    out[x] = c > 0 ? sum / t : 0.0f;
  }
}

}  // namespace

DepthFilter::DepthFilter(ImageSize size)
    : size_(size),
      padded_width_(size.padded(kR).width),
      threads_(std::max(1, omp_get_max_threads())),
      padded_(size.padded(kR).pixels()),
      ones_(static_cast<size_t>(padded_width_), 1.0f),
      weights_(static_cast<size_t>(threads_) * kWeightRows * kForward * static_cast<size_t>(padded_width_)),
      gaussian_(bilateral_spatial_weights()) {}

float DepthFilter::run(const uint16_t* raw, size_t stride, int ratio, float metres_per_unit, float* out) {
  const int W = size_.width, H = size_.height, PW = padded_width_;
  float* padded = padded_.data();
  auto padded_row = [&](int y) { return padded + static_cast<size_t>(y + kR) * static_cast<size_t>(PW); };
  float max_depth = 0;
#pragma omp parallel for reduction(max : max_depth) schedule(dynamic, 16)
  for (int y = 0; y < H; ++y) {
    const uint16_t* in = raw + static_cast<size_t>(y * ratio) * stride;
    float* row = padded_row(y);
    for (int x = 0; x < W; ++x) {
      row[x + kR] = static_cast<float>(in[x * ratio]) * metres_per_unit;
      max_depth = std::max(max_depth, row[x + kR]);
    }
    for (int i = 0; i < kR; ++i) {  // the border replicates the edge pixels (clamped reads)
      row[i] = row[kR];
      row[kR + W + i] = row[kR + W - 1];
    }
  }
  for (int i = 1; i <= kR; ++i) {
    std::memcpy(padded_row(-i), padded_row(0), static_cast<size_t>(PW) * sizeof(float));
    std::memcpy(padded_row(H - 1 + i), padded_row(H - 1), static_cast<size_t>(PW) * sizeof(float));
  }
  // Bands of rows, each with its thread's ring of range weights: row y's, computed just before
  // row y is filtered, and the kR rows' above it, which its taps above the centre read.
  const int bands = (H + kBandRows - 1) / kBandRows;
  const size_t ring_floats = static_cast<size_t>(kWeightRows) * kForward * static_cast<size_t>(PW);
  const float* gaussian = gaussian_.data();
#pragma omp parallel num_threads(std::min(threads_, omp_get_max_threads()))
  {
    float* ring = weights_.data() + static_cast<size_t>(omp_get_thread_num()) * ring_floats;
    auto weights_of = [&](int y) {  // row y's kForward weight arrays (y >= -kR)
      return ring + static_cast<size_t>((y + kR) % kWeightRows) * kForward * static_cast<size_t>(PW);
    };
#pragma omp for schedule(dynamic, 1)
    for (int b = 0; b < bands; ++b) {
      const int y0 = b * kBandRows, y1 = std::min(H, y0 + kBandRows);
      for (int y = y0 - kR; y < y0; ++y) range_weights_row(padded_row(y) + kR, PW, W, weights_of(y));
      for (int y = y0; y < y1; ++y) {
        range_weights_row(padded_row(y) + kR, PW, W, weights_of(y));
        // Per tap the weights of this row's pixels: tap kCentre + 1 + f (after the centre) is
        // forward offset f of this row, at column x; its mirror tap m (before the centre,
        // offset (dy, dx) = -f) is the same forward offset of row y + dy, at column x + dx.
        const float* tap[kWindow];
        tap[kCentre] = ones_.data() + kR;
        for (int f = 0; f < kForward; ++f) {
          const int i = kCentre + 1 + f, m = kWindow - 1 - i;
          tap[i] = weights_of(y) + static_cast<size_t>(f) * static_cast<size_t>(PW) + kR;
          tap[m] = weights_of(y + tap_dy(m)) + static_cast<size_t>(f) * static_cast<size_t>(PW) + kR + tap_dx(m);
        }
        filter_row(padded_row(y) + kR, PW, W, gaussian, tap, out + static_cast<size_t>(y) * static_cast<size_t>(W));
      }
    }
  }
  return max_depth;
}

}  // namespace slamperf::kfusion
