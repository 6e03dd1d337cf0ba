// kfusion-cpp's line clipping (cpu/line_clipper.h): every voxel that can project into the image
// within the depth bounds lies in its line's range, the ranges are at most two voxels wider at
// each end, lines that miss (parallel and outside, NaN) get an empty range, and a line's range does
// not depend on where it sits in the batch (vector lanes, tails).
#include "line_clipper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace slamperf::test {
namespace {

using kfusion::Float3;

constexpr int kCount = 256;  // voxels per line
constexpr float kFar = 5.0f;
const kfusion::Intrinsics kK{50.0f, 48.0f, 31.5f, 23.5f};
const kfusion::ImageSize kSize{64, 48};

// What the integration's per-voxel test accepts, and the depth bound the clipper adds.
bool projects(Float3 a, Float3 b, int x) {
  const float t = static_cast<float>(x);
  const float px = a.x + b.x * t, py = a.y + b.y * t, pz = a.z + b.z * t;
  if (!(pz >= 1e-4f && pz <= kFar)) return false;
  const float iz = 1.0f / pz;
  const float fu = kK.fx * px * iz + kK.cx + 0.5f, fv = kK.fy * py * iz + kK.cy + 0.5f;
  return fu >= 0 && fu < static_cast<float>(kSize.width) && fv >= 0 && fv < static_cast<float>(kSize.height);
}

struct Lines {
  std::vector<float> x, y, z;
  void add(Float3 a) {
    x.push_back(a.x);
    y.push_back(a.y);
    z.push_back(a.z);
  }
  int size() const { return static_cast<int>(x.size()); }
};

Lines random_lines(std::mt19937& rng, int n) {
  std::uniform_real_distribution<float> xy(-3.0f, 3.0f), depth(-1.0f, 6.0f);
  Lines lines;
  for (int j = 0; j < n; ++j) lines.add({xy(rng), xy(rng), depth(rng)});
  return lines;
}

// Returns how many lines have a projecting voxel.
int expect_ranges_cover_the_projecting_voxels(Float3 b, const Lines& lines) {
  const kfusion::LineClipper clipper(b, kK, kSize, kFar);
  const int n = lines.size();
  std::vector<int> first(static_cast<size_t>(n)), last(static_cast<size_t>(n));
  clipper.ranges(lines.x.data(), lines.y.data(), lines.z.data(), n, kCount, first.data(), last.data());
  int hits = 0, projecting = 0, ranged = 0;
  for (int j = 0; j < n; ++j) {
    const size_t J = static_cast<size_t>(j);
    const Float3 a{lines.x[J], lines.y[J], lines.z[J]};
    int lo = kCount, hi = -1;
    for (int x = 0; x < kCount; ++x)
      if (projects(a, b, x)) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    // One line alone gives the same range as within the batch.
    int f1 = -7, l1 = -7;
    clipper.ranges(&lines.x[J], &lines.y[J], &lines.z[J], 1, kCount, &f1, &l1);
    EXPECT_EQ(f1, first[J]) << "line " << j;
    EXPECT_EQ(l1, last[J]) << "line " << j;
    if (hi < 0) continue;  // no voxel projects; the range may still hold the crossing's margin
    ++hits;
    EXPECT_LE(first[J], lo) << "line " << j;
    EXPECT_GE(last[J], hi) << "line " << j;
    projecting += hi - lo + 1;
    ranged += last[J] - first[J] + 1;
  }
  // The ranges add up to two voxels at each end (the crossing rounded out, then a voxel).
  EXPECT_LE(ranged, projecting + 4 * hits);
  return hits;
}

TEST(LineClipper, RangesHoldEveryProjectingVoxelAndAFewMore) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> dir(-1.0f, 1.0f);
  int hits = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Float3 b{dir(rng), dir(rng), dir(rng)};
    const float scale = 0.03f / std::sqrt(b.x * b.x + b.y * b.y + b.z * b.z);
    b = {b.x * scale, b.y * scale, b.z * scale};
    hits += expect_ranges_cover_the_projecting_voxels(b, random_lines(rng, 1 + trial * 7));  // 1 .. 134 lines
  }
  EXPECT_GT(hits, 100);  // the lines do cross the frustum
}

TEST(LineClipper, LinesParallelToAPlaneAreClippedByTheirStart) {
  // b along x: the depth planes are parallel to every line, so a line's depth decides alone.
  const Float3 b{0.02f, 0, 0};
  std::mt19937 rng(11);
  EXPECT_GT(expect_ranges_cover_the_projecting_voxels(b, random_lines(rng, 37)), 3);
  const kfusion::LineClipper clipper(b, kK, kSize, kFar);
  Lines lines;
  lines.add({-2.0f, 0.0f, -0.5f});  // behind the camera
  lines.add({-2.0f, 0.0f, 7.0f});   // beyond the far bound
  lines.add({-2.0f, 0.0f, 2.0f});   // in view
  const float nan = std::numeric_limits<float>::quiet_NaN();
  lines.add({nan, 0.0f, 2.0f});
  lines.add({-2.0f, 0.0f, nan});
  int first[5], last[5];
  clipper.ranges(lines.x.data(), lines.y.data(), lines.z.data(), 5, kCount, first, last);
  EXPECT_GT(first[0], last[0]);
  EXPECT_GT(first[1], last[1]);
  EXPECT_LE(first[2], last[2]);
  EXPECT_GT(first[3], last[3]);
  EXPECT_GT(first[4], last[4]);
}

}  // namespace
}  // namespace slamperf::test
