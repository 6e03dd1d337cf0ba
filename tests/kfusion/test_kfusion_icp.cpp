// kfusion-cpp's ICP rows (cpu/icp_reduction.h): the vectorised association and sums against
// SLAMBench's track-and-reduce written plainly, pixel by pixel with early exits, on rows that
// exercise every reject reason (no normal, off the image, NaN vertex, no reference normal, too
// far, normals apart), row lengths around the chunk and vector widths.
#include "icp_reduction.h"
#include "kfusion_types.h"
#include "vec3.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace slamperf::test {
namespace {

using kfusion::Float3;
using kfusion::Mat4f;
using kfusion::Reduction;

void reference_row(const Float3* vert, const Float3* norm, int W, const Float3* ref_vertex, const Float3* ref_normal,
                   int refW, int refH, const Mat4f& pose, const Mat4f& view, double* s) {
  using namespace kfusion;
  for (int x = 0; x < W; ++x) {
    if (norm[x].x == kInvalidNormal) {
      s[Reduction::kOtherRejects] += 1;
      continue;
    }
    const Float3 pv = transform(pose, vert[x]);
    const Float3 pp = transform(view, pv);
    const float u = pp.x / pp.z, v = pp.y / pp.z;
    if (!(pp.z > 0 && u >= 0 && u <= static_cast<float>(refW - 1) && v >= 0 && v <= static_cast<float>(refH - 1))) {
      s[Reduction::kOtherRejects] += 1;
      continue;
    }
    const size_t q = static_cast<size_t>(static_cast<int>(v + 0.5f)) * static_cast<size_t>(refW) +
                     static_cast<size_t>(static_cast<int>(u + 0.5f));
    const Float3 rn = ref_normal[q];
    if (rn.x == kInvalidNormal) {
      s[Reduction::kOtherRejects] += 1;
      continue;
    }
    const Float3 diff = ref_vertex[q] - pv;
    if (!(length(diff) <= kDistThreshold)) {
      s[Reduction::kTooFar] += 1;
      continue;
    }
    if (!(dot(rotate(pose, norm[x]), rn) >= kNormalThreshold)) {
      s[Reduction::kNormalMismatch] += 1;
      continue;
    }
    const float e = dot(rn, diff);
    const Float3 c = cross(pv, rn);
    const double J[6] = {rn.x, rn.y, rn.z, c.x, c.y, c.z};
    s[Reduction::kErrorSquared] += static_cast<double>(e) * e;
    int k = Reduction::kJtJ;
    for (int i = 0; i < 6; ++i) {
      s[Reduction::kJte + i] += J[i] * e;
      for (int j = i; j < 6; ++j) s[k++] += J[i] * J[j];
    }
    s[Reduction::kInliers] += 1;
  }
}

Mat4f rigid(float yaw, Float3 t) {
  Mat4f m{};
  const float c = std::cos(yaw), s = std::sin(yaw);
  const float r[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.m[4 * i + j] = r[3 * i + j];
  }
  m.m[3] = t.x;
  m.m[7] = t.y;
  m.m[11] = t.z;
  m.m[15] = 1;
  return m;
}

TEST(IcpRows, MatchPlainTrackAndReduce) {
  constexpr int refW = 80, refH = 60;
  constexpr float f = 70, cx = 39.5f, cy = 29.5f;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> uni(0, 1);
  // Reference: a wall at z = 2 m seen from the origin (identity reference pose), normals -z with
  // a tilt, a few missing.
  std::vector<Float3> ref_vertex(refW * refH), ref_normal(refW * refH);
  for (int y = 0; y < refH; ++y)
    for (int x = 0; x < refW; ++x) {
      const float z = 2.0f + 0.02f * uni(rng);
      ref_vertex[y * refW + x] = {z * (x - cx) / f, z * (y - cy) / f, z};
      const float tilt = 0.3f * uni(rng);
      ref_normal[y * refW + x] =
          uni(rng) < 0.05f ? Float3{kfusion::kInvalidNormal, 0, 0} : kfusion::normalize(Float3{tilt, 0, -1});
    }
  Mat4f view{};  // K * identity
  view.m[0] = f;
  view.m[2] = cx;
  view.m[5] = f;
  view.m[6] = cy;
  view.m[10] = 1;
  view.m[15] = 1;
  const Mat4f pose = rigid(0.02f, {0.01f, -0.005f, 0.02f});
  int checked = 0;
  for (int W : {1, 15, 16, 17, 63, 64, 65, 101, 200, 700}) {  // 700: three passes of 320 at most
    std::vector<Float3> vert(W), norm(W);
    for (int x = 0; x < W; ++x) {
      // Points near the wall, some off it (too far), some outside the view, some behind.
      const float u = -20 + 120 * uni(rng), v = 60 * uni(rng);
      const float z = 2.0f + (uni(rng) < 0.15f ? 0.5f : 0.03f * uni(rng)) * (uni(rng) < 0.05f ? -5.0f : 1.0f);
      vert[x] = {z * (u - cx) / f, z * (v - cy) / f, z};
      const float r = uni(rng);
      norm[x] = r < 0.08f   ? Float3{kfusion::kInvalidNormal, 0, 0}
                : r < 0.16f ? kfusion::normalize(Float3{1, 0, -0.3f})  // normals apart
                            : kfusion::normalize(Float3{0.1f * uni(rng), 0, -1});
      if (uni(rng) < 0.02f) vert[x].x = std::numeric_limits<float>::quiet_NaN();
    }
    double a[Reduction::kSize] = {}, b[Reduction::kSize] = {};
    reference_row(vert.data(), norm.data(), W, ref_vertex.data(), ref_normal.data(), refW, refH, pose, view, a);
    kfusion::track_pixels(vert.data(), norm.data(), W, ref_vertex.data(), ref_normal.data(), refW, refH, pose, view, b);
    for (int i = Reduction::kInliers; i < Reduction::kSize; ++i) EXPECT_EQ(a[i], b[i]) << "W " << W << " count " << i;
    // The same products, added in another order: equal to rounding in double.
    for (int i = 0; i < Reduction::kInliers; ++i) {
      EXPECT_NEAR(a[i], b[i], 1e-12 * (1 + std::fabs(a[i]))) << "W " << W << " sum " << i;
      EXPECT_TRUE(std::isfinite(b[i])) << "W " << W << " sum " << i;
    }
    checked += W;
    if (W == 200) {  // every reason occurs
      for (int i = Reduction::kInliers; i < Reduction::kSize; ++i) EXPECT_GT(a[i], 0) << "count " << i;
    }
  }
  EXPECT_EQ(checked, 1242);
}

}  // namespace
}  // namespace slamperf::test
