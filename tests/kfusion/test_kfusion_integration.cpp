// kfusion-cpp's TSDF row kernels (cpu/tsdf_integration.h): the portable loop against a plain
// per-voxel reference of the update rule, and the AVX-512 kernel against the portable one bit
// for bit (random lines through and around the frustum, NaN and zero depth, every tail length),
// then whole volumes and raycasts of a real frame with either kernel, and on one thread or many.
#include "cpu_backend.h"
#include "pose_math.h"
#include "tests/kfusion/scene_backend_setup.h"
#include "tests/kfusion/synthetic_scene.h"
#include "tsdf_blocks.h"
#include "tsdf_integration.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace slamperf::test {
namespace {

using kfusion::Float3;
using kfusion::IntegrationIsa;
using kfusion::RowParams;
using kfusion::RowResult;
using kfusion::Voxel;

constexpr int kWidth = 64, kHeight = 48, kLine = 512;

// One voxel's update, as SLAMBench's integrateKernel makes it once the depth is read: diff / mu
// is `scaled`.
void update_voxel(Voxel& v, float scaled) {
  const float sdf = std::min(1.0f, scaled);
  const float w = v.weight;
  const float mean = (w * (static_cast<float>(v.tsdf) * (1.0f / kfusion::kTsdfScale)) + sdf) / (w + 1);
  v.tsdf = static_cast<int16_t>(static_cast<int32_t>(std::clamp(mean, -1.0f, 1.0f) * kfusion::kTsdfScale));
  v.weight = static_cast<int16_t>(std::min<int>(v.weight + 1, kfusion::kMaxWeight));
}

void mark_nonempty(const Voxel& v, int x, RowResult& r) {
  if (v.tsdf != static_cast<int16_t>(kfusion::kTsdfScale)) r.nonempty_blocks |= uint64_t{1} << (x >> 3);
}

// The update rule voxel by voxel, written plainly: SLAMBench's integrateKernel on one line, the
// projection made in the line's homogeneous image coordinates (kfusion::LineProjection) as the
// kernels make it. A pixel coordinate of -0 counts as outside the image, as in the kernels.
RowResult reference_row(Voxel* row, int first, int last, Float3 a, Float3 b, const RowParams& p) {
  const kfusion::LineProjection l = kfusion::line_projection(a, b, p);
  RowResult r;
  for (int x = first; x <= last; ++x) {
    const float t = static_cast<float>(x);
    const float pz = l.z0 + l.z1 * t;
    const float iz = 1.0f / pz;
    const float fu = (l.u0 + l.u1 * t) * iz, fv = (l.v0 + l.v1 * t) * iz;
    if (pz >= 1e-4f && !std::signbit(fu) && fu < p.width && !std::signbit(fv) && fv < p.height) {
      const float d = p.depth[static_cast<int>(fv) * p.stride + static_cast<int>(fu)];
      const float scaled = (d - pz) * (std::sqrt((l.q2 * t + l.q1) * t + l.q0) * iz);
      if (d > 0 && scaled > -1) {
        update_voxel(row[x], scaled);
        ++r.updated;
      }
    }
    mark_nonempty(row[x], x, r);
  }
  return r;
}

// The same rule in SLAMBench's own form: the voxel's camera coordinates, then x/z and y/z.
RowResult slambench_row(Voxel* row, int first, int last, Float3 a, Float3 b, const RowParams& p) {
  RowResult r;
  for (int x = first; x <= last; ++x) {
    const float t = static_cast<float>(x);
    const float px = a.x + b.x * t, py = a.y + b.y * t, pz = a.z + b.z * t;
    const float iz = 1.0f / pz;
    const float fu = p.fx * px * iz + p.cx + 0.5f, fv = p.fy * py * iz + p.cy + 0.5f;
    if (pz >= 1e-4f && fu >= 0 && fu < p.width && fv >= 0 && fv < p.height) {
      const float d = p.depth[static_cast<int>(fv) * p.stride + static_cast<int>(fu)];
      const float ux = px * iz, uy = py * iz;
      const float diff = (d - pz) * std::sqrt(1 + ux * ux + uy * uy);
      if (d > 0 && diff > -p.mu) {
        update_voxel(row[x], diff / p.mu);
        ++r.updated;
      }
    }
    mark_nonempty(row[x], x, r);
  }
  return r;
}

struct RandomRows {
  std::mt19937 rng{20261213};
  std::vector<float> depth = std::vector<float>(kWidth * kHeight);
  RowParams params{50, 50, 31.5f, 23.5f, kWidth, kHeight, kWidth, nullptr, 0.1f, 10.0f};

  RandomRows() {
    std::uniform_real_distribution<float> metres(0.3f, 4.0f);
    std::uniform_int_distribution<int> kind(0, 19);
    for (float& d : depth) {
      const int k = kind(rng);
      d = k == 0 ? 0.0f : k == 1 ? std::numeric_limits<float>::quiet_NaN() : metres(rng);
    }
    params.depth = depth.data();
  }
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }
  // A range [first, last] of the line, at any start, at most max_extra + 1 voxels long.
  void span(int max_extra, int& first, int& last) {
    first = integer(0, kLine - 1);
    const int extra = integer(0, max_extra);
    last = integer(first, std::min(kLine - 1, first + extra));
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

  // A line that starts near the camera axis and crosses the frustum at some angle, sometimes
  // from behind the camera; voxel spacing about 1-2 cm.
  void line(Float3& a, Float3& b) {
    a = {uniform(-2, 2), uniform(-1.5f, 1.5f), uniform(-0.5f, 3.5f)};
    const Float3 dir{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    b = kfusion::normalize(dir) * uniform(0.005f, 0.02f);
  }
  std::vector<Voxel> voxels() {
    std::vector<Voxel> v(kLine);
    for (Voxel& x : v) {
      const int k = integer(0, 3);
      x.tsdf = k == 0 ? static_cast<int16_t>(kfusion::kTsdfScale) : static_cast<int16_t>(integer(-32766, 32766));
      x.weight = static_cast<int16_t>(k == 0 ? 0 : integer(0, kfusion::kMaxWeight));
    }
    return v;
  }

  // One case: a line, a range of it and the line's voxels before the update.
  struct Case {
    Float3 a, b;
    int first, last;
    std::vector<Voxel> before;
  };
  Case next(int max_extra) {
    Case c;
    line(c.a, c.b);
    span(max_extra, c.first, c.last);
    c.before = voxels();
    return c;
  }
};

::testing::AssertionResult same_voxels(const std::vector<Voxel>& a, const std::vector<Voxel>& b) {
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].tsdf != b[i].tsdf || a[i].weight != b[i].weight)
      return ::testing::AssertionFailure() << "voxel " << i << ": tsdf " << a[i].tsdf << " vs " << b[i].tsdf
                                           << ", weight " << a[i].weight << " vs " << b[i].weight;
  return ::testing::AssertionSuccess();
}

// The line's tsdf plane (tsdf_plane.h) as the back-end keeps it: each voxel's tsdf.
std::vector<int16_t> plane_of(const std::vector<Voxel>& row) {
  std::vector<int16_t> plane(row.size());
  for (size_t i = 0; i < row.size(); ++i) plane[i] = row[i].tsdf;
  return plane;
}

::testing::AssertionResult plane_mirrors(const std::vector<int16_t>& plane, const std::vector<Voxel>& row) {
  for (size_t i = 0; i < row.size(); ++i)
    if (plane[i] != row[i].tsdf)
      return ::testing::AssertionFailure() << "plane entry " << i << " is " << plane[i] << ", the voxel's tsdf "
                                           << row[i].tsdf;
  return ::testing::AssertionSuccess();
}

TEST(TsdfRowKernel, PortableMatchesThePlainUpdateRule) {
  RandomRows in;
  const kfusion::RowKernel kernel = kfusion::row_kernel(IntegrationIsa::portable);
  ASSERT_NE(kernel, nullptr);
  uint64_t updated = 0;
  for (int i = 0; i < 10000; ++i) {
    const auto [a, b, first, last, before] = in.next(200);
    std::vector<Voxel> expected = before, got = before;
    std::vector<int16_t> plane = plane_of(got);
    const RowResult want = reference_row(expected.data(), first, last, a, b, in.params);
    // Every other line without a plane (the back-end has none where the 16-ray raycast cannot run).
    const RowResult r =
        kernel(got.data(), i % 2 ? plane.data() : nullptr, first, last, kfusion::line_projection(a, b, in.params), in.params);
    ASSERT_TRUE(same_voxels(expected, got)) << "line " << i << " [" << first << ", " << last << "]";
    if (i % 2) {
      ASSERT_TRUE(plane_mirrors(plane, got)) << "line " << i << " [" << first << ", " << last << "]";
    }
    ASSERT_EQ(r.updated, want.updated) << "line " << i;
    ASSERT_EQ(r.nonempty_blocks, want.nonempty_blocks) << "line " << i;
    updated += r.updated;
  }
  EXPECT_GT(updated, 10000u);  // the lines do reach into the frustum
}

// The kernels' projection (homogeneous image coordinates) against SLAMBench's (x/z, y/z): the
// same formulas rounded differently, so a voxel whose pixel coordinate or sdf lies within a
// rounding of a bound may fall the other way; anywhere else the two agree to a unit or two of
// the stored tsdf.
TEST(TsdfRowKernel, ProjectionAgreesWithSlambenchsForm) {
  RandomRows in;
  uint64_t updated = 0, decided_otherwise = 0;
  int worst_tsdf = 0;
  for (int i = 0; i < 30000; ++i) {
    const auto [a, b, first, last, before] = in.next(200);
    std::vector<Voxel> ours = before, theirs = before;
    reference_row(ours.data(), first, last, a, b, in.params);
    updated += slambench_row(theirs.data(), first, last, a, b, in.params).updated;
    for (int x = first; x <= last; ++x) {
      const bool ours_updated = ours[x].weight != before[x].weight || ours[x].tsdf != before[x].tsdf;
      const bool theirs_updated = theirs[x].weight != before[x].weight || theirs[x].tsdf != before[x].tsdf;
      if (ours_updated != theirs_updated)
        ++decided_otherwise;
      else
        worst_tsdf = std::max(worst_tsdf, std::abs(ours[x].tsdf - theirs[x].tsdf));
    }
  }
  EXPECT_GT(updated, 50000u);
  EXPECT_LE(static_cast<double>(decided_otherwise), 1e-4 * static_cast<double>(updated))
      << decided_otherwise << " of " << updated;
  EXPECT_LE(worst_tsdf, 2);
}

TEST(TsdfRowKernel, Avx512IsBitIdenticalToPortable) {
  const kfusion::RowKernel fast = kfusion::row_kernel(IntegrationIsa::avx512);
  if (!fast) GTEST_SKIP() << "this CPU (or build) has no AVX-512: only the portable kernel runs here";
  const kfusion::RowKernel portable = kfusion::row_kernel(IntegrationIsa::portable);
  RandomRows in;
  uint64_t updated = 0;
  for (int i = 0; i < 20000; ++i) {
    // Every start offset within a block and every tail length occur.
    const auto [a, b, first, last, before] = in.next(70);
    std::vector<Voxel> expected = before, got = before;
    std::vector<int16_t> plane = plane_of(got);
    const kfusion::LineProjection l = kfusion::line_projection(a, b, in.params);
    const RowResult want = portable(expected.data(), nullptr, first, last, l, in.params);
    const RowResult r = fast(got.data(), i % 2 ? plane.data() : nullptr, first, last, l, in.params);
    ASSERT_TRUE(same_voxels(expected, got)) << "line " << i << " [" << first << ", " << last << "]";
    if (i % 2) {
      ASSERT_TRUE(plane_mirrors(plane, got)) << "line " << i << " [" << first << ", " << last << "]";
    }
    ASSERT_EQ(r.updated, want.updated) << "line " << i;
    // The blocks reported: at least those given a new non-empty value, at most those holding
    // a non-empty voxel (which the portable kernel reports).
    uint64_t changed = 0;
    for (int x = first; x <= last; ++x)
      if ((got[x].tsdf != before[x].tsdf || got[x].weight != before[x].weight) &&
          got[x].tsdf != static_cast<int16_t>(kfusion::kTsdfScale))
        changed |= uint64_t{1} << (x >> 3);
    ASSERT_EQ(r.nonempty_blocks & changed, changed) << "line " << i;
    ASSERT_EQ(r.nonempty_blocks & ~want.nonempty_blocks, 0u) << "line " << i;
    updated += r.updated;
  }
  EXPECT_GT(updated, 10000u);
}

kfusion::BackendSetup room_setup(const SyntheticSequence& seq) {
  return backend_setup_for(seq.camera, {{128, 128, 128}, {8, 8, 8}});
}

// Two frames of the synthetic room (Kinect noise) and, per frame, the camera's pose in the
// volume (4 m in along each axis).
SyntheticSequence two_room_frames() {
  SequenceOptions opt;
  opt.frames = 2;
  opt.sweep_fraction = 1.0 / 299;
  opt.kinect_noise = true;
  return make_room_sequence(opt);
}

kfusion::Mat4f pose_in_volume(const SyntheticSequence& seq, size_t frame) {
  Eigen::Matrix4d pose = seq.poses[frame];
  pose.topRightCorner<3, 1>() += Eigen::Vector3d(4, 4, 4);
  return kfusion::to_mat4f(pose);
}

void preprocess(kfusion::CpuBackend& b, const SyntheticSequence& seq, size_t frame) {
  b.preprocess(seq.depth[frame].data(), static_cast<size_t>(seq.camera.width),
               static_cast<float>(1.0 / seq.camera.depth_scale));
}

// The back-end's integration (frustum bounding per slice, clipping per line, prefetching,
// whichever kernel) against the plain rule applied to every voxel of the volume, unclipped:
// the clipping must never drop a voxel the rule updates. Three poses: the room's start, and
// the camera turned and moved so the frustum crosses the volume's faces and corners.
TEST(TsdfRowKernel, ClippedIntegrationEqualsThePlainRuleOnEveryVoxel) {
  SequenceOptions opt;
  opt.frames = 1;
  const SyntheticSequence seq = make_room_sequence(opt);
  const kfusion::BackendSetup setup = room_setup(seq);
  const kfusion::VolumeShape& vol = setup.volume;
  const Eigen::Vector3d offsets[3] = {{4, 4, 4}, {0.5, 7.5, 4}, {7.8, 0.3, 7.6}};
  const Eigen::Vector3d axes[3] = {{0, 0, 1}, {1, 1, 0}, {-1, 2, 1}};
  const double angles[3] = {0, 2.4, -1.1};
  for (int c = 0; c < 3; ++c) {
    kfusion::CpuBackend backend(setup);
    preprocess(backend, seq, 0);
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angles[c], axes[c].normalized()).toRotationMatrix() *
                                 seq.poses[0].topLeftCorner<3, 3>();
    pose.topRightCorner<3, 1>() = offsets[c];
    const kfusion::Mat4f m = kfusion::to_mat4f(pose);
    backend.integrate(m);
    std::vector<Voxel> got(vol.voxels());
    backend.read_volume(got.data());

    std::vector<float> depth(setup.compute.pixels());
    backend.read_map(kfusion::MapKind::kFilteredDepth, 0, depth.data());
    const RowParams params{setup.k[0].fx, setup.k[0].fy, setup.k[0].cx, setup.k[0].cy,
                           static_cast<float>(setup.compute.width), static_cast<float>(setup.compute.height),
                           setup.compute.width, depth.data(), setup.mu, 1.0f / setup.mu};
    const kfusion::Mat4f inv = kfusion::rigid_inverse(m);
    const float vx = vol.voxel_size(0), vy = vol.voxel_size(1), vz = vol.voxel_size(2);
    const Float3 step = kfusion::rotate(inv, Float3{vx, 0, 0});
    std::vector<Voxel> want(vol.voxels(), Voxel{static_cast<int16_t>(kfusion::kTsdfScale), 0});
    uint64_t updated = 0;
    for (int z = 0; z < vol.res[2]; ++z)
      for (int y = 0; y < vol.res[1]; ++y) {
        const Float3 a = kfusion::transform(inv, Float3{0.5f * vx, (static_cast<float>(y) + 0.5f) * vy,
                                                        (static_cast<float>(z) + 0.5f) * vz});
        Voxel* row = want.data() + static_cast<size_t>(vol.res[0]) * (static_cast<size_t>(y) + static_cast<size_t>(vol.res[1]) * static_cast<size_t>(z));
        updated += reference_row(row, 0, vol.res[0] - 1, a, step, params).updated;
      }
    EXPECT_GT(updated, 1000u) << "pose " << c;  // the corner pose sees little of the volume
    EXPECT_EQ(backend.last_integrated_voxels(), updated) << "pose " << c;
    EXPECT_TRUE(same_voxels(want, got)) << "pose " << c;
  }
}

// The same two frames integrated on one thread and on a team of three, the team larger than
// when the back-end was made (so its per-thread copies of the depth image are made on the way):
// identical volumes, whatever the threads' shares of the slices.
TEST(TsdfRowKernel, OneThreadAndATeamIntegrateTheSameVolume) {
  const SyntheticSequence seq = two_room_frames();
  const kfusion::BackendSetup setup = room_setup(seq);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  kfusion::CpuBackend alone(setup), team(setup);
  std::vector<std::vector<Voxel>> volumes;
  for (auto [b, n] : {std::pair{&alone, 1}, std::pair{&team, 3}}) {
    omp_set_num_threads(n);
    for (size_t f = 0; f < 2; ++f) {
      preprocess(*b, seq, f);
      b->integrate(pose_in_volume(seq, f));
    }
    volumes.emplace_back(setup.volume.voxels());
    b->read_volume(volumes.back().data());
  }
  omp_set_num_threads(threads);
  EXPECT_GT(alone.last_integrated_voxels(), 30000u);
  EXPECT_EQ(alone.last_integrated_voxels(), team.last_integrated_voxels());
  EXPECT_TRUE(same_voxels(volumes[0], volumes[1]));
}

// Two frames of the synthetic room integrated by two back-ends, one per kernel: identical
// volumes, identical raycasts (so identical block occupancy too).
TEST(TsdfRowKernel, WholeVolumeAndRaycastAgreeAcrossKernels) {
  const SyntheticSequence seq = two_room_frames();
  const kfusion::BackendSetup setup = room_setup(seq);
  kfusion::CpuBackend portable(setup), best(setup);
  ASSERT_TRUE(portable.set_integration_isa(IntegrationIsa::portable));
  EXPECT_EQ(best.integration_isa(), kfusion::best_integration_isa());
  if (best.integration_isa() == IntegrationIsa::portable)
    GTEST_SKIP() << "this CPU (or build) has no AVX-512: both back-ends would run the portable kernel";
  std::vector<std::vector<float>> maps;
  std::vector<std::vector<Voxel>> volumes;
  for (kfusion::CpuBackend* b : {&portable, &best}) {
    for (size_t f = 0; f < 2; ++f) {
      preprocess(*b, seq, f);
      b->build_pyramid();
      b->integrate(pose_in_volume(seq, f));
      if (f == 1) b->raycast(pose_in_volume(seq, f));
    }
    volumes.emplace_back(setup.volume.voxels());
    b->read_volume(volumes.back().data());
    maps.emplace_back(setup.compute.pixels() * 3);
    b->read_map(kfusion::MapKind::kRaycastVertex, 0, maps.back().data());
  }
  EXPECT_GT(portable.last_integrated_voxels(), 30000u);
  EXPECT_EQ(portable.last_integrated_voxels(), best.last_integrated_voxels());
  EXPECT_TRUE(same_voxels(volumes[0], volumes[1]));
  EXPECT_EQ(std::memcmp(maps[0].data(), maps[1].data(), maps[0].size() * sizeof(float)), 0);
}

}  // namespace
}  // namespace slamperf::test
