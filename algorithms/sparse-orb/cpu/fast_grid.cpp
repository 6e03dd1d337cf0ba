#include "fast_grid.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace slamperf::sparse_orb {
namespace {

// 16 pixels in one SSE2 / NEON register (GCC and Clang vector extensions).
typedef uint8_t U8x16 __attribute__((vector_size(16)));

template <class V>
V vmin(V a, V b) {
  return a < b ? a : b;
}
template <class V>
V vmax(V a, V b) {
  return a > b ? a : b;
}

// The largest over all 16 arcs of 9 contiguous circle pixels of the arc's smallest value.
template <class V>
V best_arc(const V (&x)[16]) {
  V m2[16], m4[16], best{};
#pragma GCC unroll 16
  for (int k = 0; k < 16; ++k) m2[k] = vmin(x[k], x[(k + 1) & 15]);
#pragma GCC unroll 16
  for (int k = 0; k < 16; ++k) m4[k] = vmin(m2[k], m2[(k + 2) & 15]);
#pragma GCC unroll 16
  for (int k = 0; k < 16; ++k) best = vmax(best, vmin(vmin(m4[k], m4[(k + 4) & 15]), x[(k + 8) & 15]));
  return best;
}

// FAST's circle of radius 3 (dx, dy), in order around it.
constexpr int kCircle[16][2] = {{0, 3},  {1, 3},   {2, 2},   {3, 1},   {3, 0},  {3, -1}, {2, -2}, {1, -3},
                                {0, -3}, {-1, -3}, {-2, -2}, {-3, -1}, {-3, 0}, {-3, 1}, {-2, 2}, {-1, 3}};

// Scores of `n` pixels from `centre` on: a pixel is a corner at threshold t when 9 contiguous
// circle pixels are all brighter than it by more than t, or all darker by more than t, so its
// score is the best arc's smallest difference less one.
template <class V>
V score_lanes(const uint8_t* centre, const std::ptrdiff_t (&offset)[16], V min_arc) {
  const auto load = [](const uint8_t* p) {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  const V v = load(centre);
  V brighter[16], darker[16];
#pragma GCC unroll 16
  for (int k = 0; k < 16; ++k) {
    const V p = load(centre + offset[k]);
    brighter[k] = vmax(p, v) - v;
    darker[k] = v - vmin(p, v);
  }
  const V a = vmax(best_arc(brighter), best_arc(darker));
  const V one = V{} + 1;
  return a > min_arc ? V(a - one) : V{};
}

// Calls `lanes(x)` for the 16 pixels from x on, for every x in [0, n) step 16 (the last block
// moved back to end at n, recomputing some pixels with the same result), and `one(x)` for each
// pixel where n < 16.
template <class Lanes, class One>
void for_blocks(int n, Lanes lanes, One one) {
  if (n < 16) {
    for (int x = 0; x < n; ++x) one(x);
    return;
  }
  for (int x = 0; x < n; x += 16) lanes(std::min(x, n - 16));
}

U8x16 load16(const uint8_t* p) {
  U8x16 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

void FastGrid::score_area(const cv::Mat& image, int border, int min_threshold) {
  score_.create(image.size(), CV_8UC1);
  score_.setTo(0);
  peak_.create(image.size(), CV_8UC1);
  peak_.setTo(0);
  const std::ptrdiff_t step = static_cast<std::ptrdiff_t>(image.step1());
  std::ptrdiff_t offset[16];
  for (int k = 0; k < 16; ++k) offset[k] = kCircle[k][1] * step + kCircle[k][0];
  const int n = image.cols - 2 * border;
  const uint8_t t = static_cast<uint8_t>(min_threshold);
  for (int y = border; y < image.rows - border; ++y) {
    const uint8_t* centre = image.ptr<uint8_t>(y) + border;
    uint8_t* out = score_.ptr<uint8_t>(y) + border;
    for_blocks(
        n,
        [&](int x) {
          const U8x16 sc = score_lanes<U8x16>(centre + x, offset, U8x16{} + t);
          std::memcpy(out + x, &sc, sizeof sc);
        },
        [&](int x) { out[x] = score_lanes<uint8_t>(centre + x, offset, t); });
  }
  // Peaks: scores above all 8 neighbours' (outside the area 0).
  const std::ptrdiff_t sstep = static_cast<std::ptrdiff_t>(score_.step1());
  for (int y = border; y < image.rows - border; ++y) {
    const uint8_t* sc = score_.ptr<uint8_t>(y) + border;
    uint8_t* out = peak_.ptr<uint8_t>(y) + border;
    for_blocks(
        n,
        [&](int x) {
          const uint8_t* c = sc + x;
          const U8x16 v = load16(c);
          U8x16 around = vmax(vmax(load16(c - 1), load16(c + 1)), vmax(load16(c - sstep - 1), load16(c - sstep)));
          around = vmax(around, vmax(vmax(load16(c - sstep + 1), load16(c + sstep - 1)),
                                     vmax(load16(c + sstep), load16(c + sstep + 1))));
          const U8x16 p = v > around ? v : U8x16{};
          std::memcpy(out + x, &p, sizeof p);
        },
        [&](int x) {
          const uint8_t* c = sc + x;
          uint8_t around = 0;
          for (const std::ptrdiff_t d : {-sstep - 1, -sstep, -sstep + 1, std::ptrdiff_t{-1}, std::ptrdiff_t{1},
                                         sstep - 1, sstep, sstep + 1})
            around = std::max(around, c[d]);
          out[x] = c[0] > around ? c[0] : 0;
        });
  }
}

void FastGrid::detect(const cv::Mat& image, int border, int threshold, int min_threshold,
                      std::vector<cv::KeyPoint>& out) {
  score_area(image, border, min_threshold);
  collect_cell_corners(score_, peak_, border, threshold, min_threshold, out);
}

void collect_cell_corners(const cv::Mat& scores, const cv::Mat& peaks, int border, int threshold, int min_threshold,
                          std::vector<cv::KeyPoint>& out) {
  // The cells as ORB-SLAM2 lays them out: FAST runs on [lo, hi) of each cell widened by the
  // circle's radius, and finds corners in its interior; the interiors tile the area.
  const int lo = border - kFastRadius;
  const int hi_x = scores.cols - border + kFastRadius, hi_y = scores.rows - border + kFastRadius;
  const int span_x = hi_x - lo - 2 * kFastRadius, span_y = hi_y - lo - 2 * kFastRadius;
  const int cols = std::max(1, span_x / kFastCellSize), rows = std::max(1, span_y / kFastCellSize);
  const int cell_w = (span_x + cols - 1) / cols, cell_h = (span_y + rows - 1) / rows;
  // Corners at threshold t of the cell [xa, xb) x [ya, yb), cv::FAST's non-maximum suppression
  // with the neighbours outside the cell scoring 0: inside the cell's edge a peak of the whole
  // area (a score at least t is above all neighbours' below t anyway), on its edge the in-cell
  // neighbours compared again; returns how many.
  const auto cell_corners = [&](int xa, int xb, int ya, int yb, int t) {
    const auto beats_cell_neighbours = [&](int x, int y, int score) {
      for (int v = std::max(y - 1, ya); v <= std::min(y + 1, yb - 1); ++v)
        for (int u = std::max(x - 1, xa); u <= std::min(x + 1, xb - 1); ++u)
          if ((u != x || v != y) && scores.ptr<uint8_t>(v)[u] >= score) return false;
      return true;
    };
    size_t found = 0;
    const auto keep = [&](int x, int y, int score) {
      out.emplace_back(static_cast<float>(x), static_cast<float>(y), 7.f, -1.f, static_cast<float>(score));
      ++found;
    };
    for (int y = ya; y < yb; ++y) {
      const uint8_t* sc = scores.ptr<uint8_t>(y);
      if (y == ya || y == yb - 1) {
        for (int x = xa; x < xb; ++x)
          if (sc[x] >= t && beats_cell_neighbours(x, y, sc[x])) keep(x, y, sc[x]);
        continue;
      }
      if (sc[xa] >= t && beats_cell_neighbours(xa, y, sc[xa])) keep(xa, y, sc[xa]);
      const uint8_t* peak = peaks.ptr<uint8_t>(y);
      for (int x = xa + 1; x < xb - 1; ++x) {
        if (x + 8 <= xb - 1) {  // skip runs without a peak 8 at a time
          uint64_t eight;
          std::memcpy(&eight, peak + x, 8);
          if (eight == 0) {
            x += 7;
            continue;
          }
        }
        if (peak[x] >= t) keep(x, y, peak[x]);
      }
      if (xb - 1 > xa && sc[xb - 1] >= t && beats_cell_neighbours(xb - 1, y, sc[xb - 1])) keep(xb - 1, y, sc[xb - 1]);
    }
    return found;
  };
  for (int r = 0; r < rows; ++r) {
    const int y0 = lo + r * cell_h;
    if (y0 + 2 * kFastRadius >= hi_y) break;
    const int y1 = std::min(y0 + cell_h + 2 * kFastRadius, hi_y);
    for (int c = 0; c < cols; ++c) {
      const int x0 = lo + c * cell_w;
      if (x0 + 2 * kFastRadius >= hi_x) break;
      const int x1 = std::min(x0 + cell_w + 2 * kFastRadius, hi_x);
      const int xa = x0 + kFastRadius, xb = x1 - kFastRadius, ya = y0 + kFastRadius, yb = y1 - kFastRadius;
      if (cell_corners(xa, xb, ya, yb, threshold) == 0 && min_threshold < threshold)
        cell_corners(xa, xb, ya, yb, min_threshold);
    }
  }
}

}  // namespace slamperf::sparse_orb
