// Kernel-level agreement: every OpenCL kernel against its CPU (OpenMP) counterpart on the
// same inputs — preprocessing, pyramid/vertex/normal maps, ICP track+reduce, integration,
// raycast and rendering.
#include "cpu_backend.h"
#include "opencl_backend.h"
#include "pose_math.h"
#include "tests/kfusion/scene_backend_setup.h"
#include "tests/kfusion/synthetic_scene.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace slamperf::test {
namespace {

using kfusion::BackendSetup;
using kfusion::MapKind;

// The image sizes: the bench's 320x240, and 108x84, whose rows and pyramid levels are no
// multiple of 16 (the tails of the kernels that handle 16 pixels per work-item).
struct ImageSizeParam {
  int width, height;
};

class KernelAgreement : public ::testing::TestWithParam<ImageSizeParam> {
 protected:
  void SetUp() override {
    SequenceOptions opt;
    const double s = GetParam().width / 320.0;
    opt.camera.width = GetParam().width;
    opt.camera.height = GetParam().height;
    opt.camera.fx = opt.camera.fy = 262.5 * s;
    opt.camera.cx = (GetParam().width - 1) / 2.0;
    opt.camera.cy = (GetParam().height - 1) / 2.0;
    opt.frames = 2;
    opt.sweep_fraction = 1.0 / 299;  // two consecutive frames of the 300-frame sweep
    opt.kinect_noise = true;  // exercise the bilateral filter's range term
    seq_ = make_room_sequence(opt);
    setup_ = backend_setup_for(seq_.camera, {{128, 128, 128}, {8, 8, 8}});
    cpu_ = std::make_unique<kfusion::CpuBackend>(setup_);
    try {
      gpu_ = std::make_unique<kfusion::OpenclBackend>(setup_, kfusion::cl::DeviceChoice{}, [](int64_t) {});
    } catch (const std::runtime_error& e) {
      GTEST_SKIP() << "no usable OpenCL device: " << e.what();
    }
    pose0_ = Eigen::Matrix4d::Identity();
    pose0_.topRightCorner<3, 1>() = Eigen::Vector3d(4, 4, 4);
  }

  // Each back-end preprocesses the sequence's frame and builds its pyramid.
  void preprocess(std::initializer_list<kfusion::Backend*> backends, size_t frame) {
    for (kfusion::Backend* b : backends) {
      b->preprocess(seq_.depth[frame].data(), static_cast<size_t>(seq_.camera.width),
                    static_cast<float>(1.0 / seq_.camera.depth_scale));
      b->build_pyramid();
      b->finish();
    }
  }
  void both_preprocess(size_t frame) { preprocess({cpu_.get(), gpu_.get()}, frame); }
  // ICP's projection into the reference maps raycast from pose0_.
  kfusion::Mat4f reference_view() const {
    return kfusion::to_mat4f(kfusion::camera_matrix(setup_.k[0]) * kfusion::rigid_inverse(pose0_));
  }

  std::vector<float> map(kfusion::Backend& b, MapKind kind, int level, size_t per_pixel) {
    const size_t n = static_cast<size_t>(setup_.compute.width >> level) * static_cast<size_t>(setup_.compute.height >> level);
    std::vector<float> v(n * per_pixel);
    b.read_map(kind, level, v.data());
    return v;
  }

  // Fraction of elements differing by more than `tol`.
  static double mismatch(const std::vector<float>& a, const std::vector<float>& b, float tol) {
    EXPECT_EQ(a.size(), b.size());
    size_t bad = 0;
    for (size_t i = 0; i < a.size(); ++i)
      if (!(std::fabs(a[i] - b[i]) <= tol)) ++bad;
    return static_cast<double>(bad) / static_cast<double>(a.size());
  }

  // Both back-ends preprocess frame 0; kfusion-cpp integrates it from pose0_ and raycasts: the
  // reference maps ICP tests hand to the OpenCL back-end.
  std::pair<std::vector<float>, std::vector<float>> frame0_reference() {
    both_preprocess(0);
    const kfusion::Mat4f pose = kfusion::to_mat4f(pose0_);
    cpu_->integrate(pose);
    cpu_->raycast(pose);
    return {map(*cpu_, MapKind::kRaycastVertex, 0, 3), map(*cpu_, MapKind::kRaycastNormal, 0, 3)};
  }

  // Both back-ends integrate frame 0 from pose0_; their volumes must agree.
  void integration_agrees(kfusion::OpenclBackend& gpu);

  SyntheticSequence seq_;
  BackendSetup setup_;
  std::unique_ptr<kfusion::CpuBackend> cpu_;
  std::unique_ptr<kfusion::OpenclBackend> gpu_;
  Eigen::Matrix4d pose0_;
};

TEST_P(KernelAgreement, DepthToMetresAndBilateralFilter) {
  both_preprocess(0);
  const auto a = map(*cpu_, MapKind::kFilteredDepth, 0, 1), b = map(*gpu_, MapKind::kFilteredDepth, 0, 1);
  EXPECT_EQ(mismatch(a, b, 1e-5f), 0.0);
  size_t valid = 0;
  for (float d : a) valid += d > 0.4f;
  EXPECT_GT(valid, a.size() * 9 / 10);  // the room fills the view
}

TEST_P(KernelAgreement, HalfSampleVertexAndNormalMaps) {
  both_preprocess(0);
  for (int l = 0; l < kfusion::kPyramidLevels; ++l) {
    EXPECT_EQ(mismatch(map(*cpu_, MapKind::kDepth, l, 1), map(*gpu_, MapKind::kDepth, l, 1), 1e-5f), 0.0) << l;
    EXPECT_EQ(mismatch(map(*cpu_, MapKind::kVertex, l, 3), map(*gpu_, MapKind::kVertex, l, 3), 1e-5f), 0.0) << l;
    // Normals come from differences of nearby vertices: allow float noise on a few pixels.
    EXPECT_LE(mismatch(map(*cpu_, MapKind::kNormal, l, 3), map(*gpu_, MapKind::kNormal, l, 3), 1e-3f), 1e-3) << l;
  }
}

TEST_P(KernelAgreement, Integration) {
  integration_agrees(*gpu_);
}

// The other integration kernel (a work-item per z column: what GPUs run; CPU devices run the
// line-of-voxels kernel above), with the raycast reading its block occupancy.
TEST_P(KernelAgreement, IntegrationColumnKernel) {
  kfusion::OpenclBackend columns(setup_, kfusion::cl::DeviceChoice{}, [](int64_t) {},
                                 kfusion::IntegrateVariant::kColumns);
  ASSERT_FALSE(columns.integrates_rows());
  integration_agrees(columns);
  const kfusion::Mat4f pose = kfusion::to_mat4f(pose0_);
  cpu_->raycast(pose);
  columns.raycast(pose);
  columns.finish();
  EXPECT_LE(mismatch(map(*cpu_, MapKind::kRaycastVertex, 0, 3), map(columns, MapKind::kRaycastVertex, 0, 3), 1e-3f),
            1e-3);
}

void KernelAgreement::integration_agrees(kfusion::OpenclBackend& gpu) {
  preprocess({cpu_.get(), &gpu}, 0);
  const kfusion::Mat4f pose = kfusion::to_mat4f(pose0_);
  cpu_->integrate(pose);
  gpu.integrate(pose);
  gpu.finish();
  const size_t n = setup_.volume.voxels();
  std::vector<kfusion::Voxel> a(n), b(n);
  cpu_->read_volume(a.data());
  gpu.read_volume(b.data());
  size_t touched = 0, bad = 0;
  for (size_t i = 0; i < n; ++i) {
    touched += a[i].weight > 0;
    if (a[i].weight != b[i].weight || std::abs(a[i].tsdf - b[i].tsdf) > 3) ++bad;
  }
  EXPECT_GT(touched, 30000u);  // the view frustum holds ~4% of the 8 m cube
  EXPECT_EQ(cpu_->last_integrated_voxels(), touched);
  // Voxels exactly on a frustum or truncation boundary may fall either way in float.
  EXPECT_LE(static_cast<double>(bad), 1e-4 * static_cast<double>(touched)) << bad << " of " << touched;
}

TEST_P(KernelAgreement, RaycastAndRender) {
  both_preprocess(0);
  const kfusion::Mat4f pose = kfusion::to_mat4f(pose0_);
  cpu_->integrate(pose);
  std::vector<kfusion::Voxel> vol(setup_.volume.voxels());
  cpu_->read_volume(vol.data());
  gpu_->write_volume(vol.data());  // identical input volume
  cpu_->raycast(pose);
  gpu_->raycast(pose);
  gpu_->finish();
  const auto va = map(*cpu_, MapKind::kRaycastVertex, 0, 3), vb = map(*gpu_, MapKind::kRaycastVertex, 0, 3);
  const auto na = map(*cpu_, MapKind::kRaycastNormal, 0, 3), nb = map(*gpu_, MapKind::kRaycastNormal, 0, 3);
  EXPECT_LE(mismatch(va, vb, 1e-3f), 1e-3);
  EXPECT_LE(mismatch(na, nb, 1e-2f), 1e-3);
  if (gpu_->cpu_device()) {
    // PoCL: IEEE operations in kfusion-cpp's order, and the 16-ray march takes each ray's own
    // steps, so the maps are the same bit for bit (GPU drivers may round divisions and square
    // roots differently, so only the tolerances above hold there).
    EXPECT_EQ(mismatch(va, vb, 0.0f), 0.0) << "vertex map";
    EXPECT_EQ(mismatch(na, nb, 0.0f), 0.0) << "normal map";
    // The blocks' reach from the block_reach kernel (what GPUs run) instead of the host.
    gpu_->set_reach_on_host(false);
    gpu_->raycast(pose);
    gpu_->finish();
    EXPECT_EQ(mismatch(va, map(*gpu_, MapKind::kRaycastVertex, 0, 3), 0.0f), 0.0) << "vertex map, reach kernel";
    EXPECT_EQ(mismatch(na, map(*gpu_, MapKind::kRaycastNormal, 0, 3), 0.0f), 0.0) << "normal map, reach kernel";
    gpu_->set_reach_on_host(true);
  }
  size_t hits = 0;
  for (size_t p = 0; p < na.size(); p += 3) hits += na[p] != kfusion::kInvalidNormal;
  EXPECT_GT(hits, na.size() / 3 * 8 / 10);
  std::vector<uint8_t> ra(setup_.compute.pixels() * 3), rb(ra.size());
  cpu_->render(ra.data());
  gpu_->render(rb.data());
  size_t bad = 0;
  for (size_t i = 0; i < ra.size(); ++i) bad += std::abs(ra[i] - rb[i]) > 2;
  EXPECT_LE(static_cast<double>(bad), 1e-3 * static_cast<double>(ra.size()));
}

// The raycast's block reach follows every change of the volume (it is recomputed only after
// one): an empty volume gives no hits; the same volume written in, kfusion-cpp's maps; raycast
// again with nothing changed (the reach kept), the same; integrated into from elsewhere, what
// kfusion-cpp gives from the same volume; emptied again, no hits.
TEST_P(KernelAgreement, RaycastFollowsEveryChangeOfTheVolume) {
  const kfusion::Mat4f pose = kfusion::to_mat4f(pose0_);
  const auto hits = [&](kfusion::Backend& b) {
    const auto n = map(b, MapKind::kRaycastNormal, 0, 3);
    size_t count = 0;
    for (size_t p = 0; p < n.size(); p += 3) count += n[p] != kfusion::kInvalidNormal;
    return count;
  };
  const size_t voxels = setup_.volume.voxels();
  std::vector<kfusion::Voxel> empty(voxels), vol(voxels);
  gpu_->read_volume(empty.data());  // as initialised
  gpu_->raycast(pose);
  EXPECT_EQ(hits(*gpu_), 0u) << "empty volume";
  both_preprocess(0);
  cpu_->integrate(pose);
  cpu_->read_volume(vol.data());
  gpu_->write_volume(vol.data());
  cpu_->raycast(pose);
  const auto expected = map(*cpu_, MapKind::kRaycastNormal, 0, 3);
  for (int again = 0; again < 2; ++again) {
    gpu_->raycast(pose);
    EXPECT_LE(mismatch(expected, map(*gpu_, MapKind::kRaycastNormal, 0, 3), 1e-2f), 1e-3) << "written, pass " << again;
  }
  EXPECT_GT(hits(*gpu_), static_cast<size_t>(setup_.compute.pixels()) / 2);
  Eigen::Matrix4d moved = pose0_;
  moved.topRightCorner<3, 1>() += Eigen::Vector3d(0.3, 0, 0.4);
  both_preprocess(1);
  cpu_->integrate(kfusion::to_mat4f(moved));
  gpu_->integrate(kfusion::to_mat4f(moved));
  cpu_->raycast(pose);
  gpu_->raycast(pose);
  EXPECT_LE(mismatch(map(*cpu_, MapKind::kRaycastNormal, 0, 3), map(*gpu_, MapKind::kRaycastNormal, 0, 3), 1e-2f), 1e-3)
      << "after integration";
  gpu_->write_volume(empty.data());
  gpu_->raycast(pose);
  EXPECT_EQ(hits(*gpu_), 0u) << "emptied";
}

TEST_P(KernelAgreement, TrackAndReduceEveryLevel) {
  const auto [rv, rn] = frame0_reference();
  const kfusion::Mat4f pose = kfusion::to_mat4f(pose0_);
  gpu_->write_reference(rv.data(), rn.data());  // identical reference maps
  both_preprocess(1);
  const kfusion::Mat4f view = reference_view();
  for (int l = 0; l < kfusion::kPyramidLevels; ++l) {
    kfusion::Reduction a{}, b{};
    cpu_->track(l, pose, view, a);
    gpu_->track(l, pose, view, b);
    const double inliers = a.sums[kfusion::Reduction::kInliers];
    EXPECT_GT(inliers, 0.5 * static_cast<double>(setup_.compute.pixels() >> (2 * l))) << l;
    EXPECT_NEAR(b.sums[kfusion::Reduction::kInliers], inliers, 1e-3 * inliers) << l;
    double total = 0;
    for (int i = 28; i < 32; ++i) total += b.sums[i];
    EXPECT_EQ(total, static_cast<double>(setup_.compute.pixels() >> (2 * l))) << "every pixel counted once";
    // Pixels on an association threshold may fall either way; what matters is the 6-DoF
    // step solved from the sums.
    EXPECT_NEAR(a.sums[0], b.sums[0], 0.02 * a.sums[0]) << l;
    kfusion::Vector6d xa, xb;
    ASSERT_TRUE(kfusion::solve_icp_step(a.sums, xa)) << l;
    ASSERT_TRUE(kfusion::solve_icp_step(b.sums, xb)) << l;
    EXPECT_LE((xa - xb).norm(), 1e-4 + 0.02 * xa.norm()) << "level " << l << ": " << xa.transpose()
                                                          << " vs " << xb.transpose();
  }
}

// On CPU devices the raycast's row bands, integration's slices and ICP's items are shared out
// among runs (RUN_SPLIT in kfusion_kernels.cl): a work-item takes units from its own run, then
// from the backs of the others. Whatever the number of runs (one, as many as the compute units,
// more than the units of a coarse ICP level), and so whichever work-item takes which unit, every
// unit is done once: the volume, the maps and the ICP sums are the same bit for bit.
TEST_P(KernelAgreement, WorkSharingRunsDoNotChangeResults) {
  if (!gpu_->cpu_device()) GTEST_SKIP() << "work sharing is for CPU devices only";
  const auto [rv, rn] = frame0_reference();
  const kfusion::Mat4f pose = kfusion::to_mat4f(pose0_), view = reference_view();
  std::vector<kfusion::Voxel> empty(setup_.volume.voxels());
  gpu_->read_volume(empty.data());  // as initialised
  struct Results {
    std::vector<kfusion::Voxel> volume;
    std::vector<float> vertex, normal;
    std::vector<double> sums;
  };
  const auto run = [&](int runs) {
    gpu_->set_split_runs(runs);
    Results r;
    gpu_->write_volume(empty.data());
    preprocess({gpu_.get()}, 0);
    gpu_->integrate(pose);
    r.volume.resize(empty.size());
    gpu_->read_volume(r.volume.data());
    gpu_->raycast(pose);
    gpu_->finish();
    r.vertex = map(*gpu_, MapKind::kRaycastVertex, 0, 3);
    r.normal = map(*gpu_, MapKind::kRaycastNormal, 0, 3);
    gpu_->write_reference(rv.data(), rn.data());
    preprocess({gpu_.get()}, 1);
    for (int l = 0; l < kfusion::kPyramidLevels; ++l) {
      kfusion::Reduction red{};
      gpu_->track(l, pose, view, red);
      r.sums.insert(r.sums.end(), std::begin(red.sums), std::end(red.sums));
    }
    return r;
  };
  const Results base = run(2);
  EXPECT_NE(std::memcmp(base.volume.data(), empty.data(), empty.size() * sizeof(kfusion::Voxel)), 0) << "integrated";
  EXPECT_GT(base.sums[kfusion::Reduction::kInliers], 0.0);
  for (int runs : {1, 3, 7, static_cast<int>(kfusion::OpenclBackend::kMaxSplitRuns)}) {
    const Results r = run(runs);
    EXPECT_EQ(std::memcmp(r.volume.data(), base.volume.data(), empty.size() * sizeof(kfusion::Voxel)), 0) << runs;
    EXPECT_EQ(mismatch(r.vertex, base.vertex, 0.0f), 0.0) << runs << " runs: vertex map";
    EXPECT_EQ(mismatch(r.normal, base.normal, 0.0f), 0.0) << runs << " runs: normal map";
    EXPECT_EQ(r.sums, base.sums) << runs << " runs: ICP sums";
  }
  EXPECT_THROW(gpu_->set_split_runs(0), std::invalid_argument);
}

// Pipeline::track's ICP loop written out on the host (the reference for track_loop): track(),
// solve, pose update and early exit per iteration, coarse to fine.
struct HostLoopResult {
  Eigen::Matrix4d pose;
  kfusion::Reduction level0{};
  bool have_level0 = false;
};
HostLoopResult host_icp_loop(kfusion::Backend& b, const kfusion::IcpLoop& loop, const kfusion::Mat4f& view,
                             Eigen::Matrix4d pose) {
  HostLoopResult r;
  for (int level = kfusion::kPyramidLevels - 1; level >= 0; --level) {
    for (int it = 0; it < loop.iterations[level]; ++it) {
      kfusion::Reduction red{};
      b.track(level, kfusion::to_mat4f(pose), view, red);
      if (level == 0) {
        r.level0 = red;
        r.have_level0 = true;
      }
      kfusion::Vector6d xi;
      if (!kfusion::solve_icp_step(red.sums, xi)) break;
      pose = kfusion::se3_exp(xi) * pose;
      if (xi.norm() < loop.threshold) break;
    }
  }
  r.pose = pose;
  return r;
}

// track_loop() (the ICP loop on the device: icp_solve, or track_reduce's last work-item solving
// on CPU devices) against the host loop on the same back-end and inputs: ICP of frame 1 from a
// pose 2 cm and 1 degree off, so every level takes several steps; then with a threshold that
// ends every level at its first step, with no iterations at all, and against an empty reference
// (every solve fails: the pose stays). The device's double-precision solve equals the host's
// to rounding, so the poses agree far below a micrometre and the level-0 sums are those of the
// same float pose.
TEST_P(KernelAgreement, IcpLoopOnTheDeviceFollowsTheHostLoop) {
  const auto [rv, rn] = frame0_reference();
  kfusion::OpenclBackend shaped(setup_, kfusion::cl::DeviceChoice{}, [](int64_t) {}, kfusion::IntegrateVariant::kAuto,
                                kfusion::KernelCode::kNative, kfusion::KernelShapes::kGpu);
  Eigen::Matrix4d start = pose0_;
  start.topLeftCorner<3, 3>() = Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
  start.topRightCorner<3, 1>() += Eigen::Vector3d(0.02, -0.01, 0.005);
  const kfusion::Mat4f view = reference_view();
  for (kfusion::OpenclBackend* b : {gpu_.get(), &shaped}) {
    const char* which = b == gpu_.get() ? "device shapes" : "GPU shapes";
    if (!b->icp_on_device()) GTEST_SKIP() << "the OpenCL device has no fp64: the pipeline runs the ICP loop";
    b->write_reference(rv.data(), rn.data());
    preprocess({b}, 1);
    const auto agree = [&](const kfusion::IcpLoop& loop, const char* what) -> Eigen::Matrix4d {
      const HostLoopResult host = host_icp_loop(*b, loop, view, start);
      double out[16];
      for (int k = 0; k < 16; ++k) out[k] = start(k / 4, k % 4);
      kfusion::Reduction level0{};
      bool have_level0 = true;
      if (!b->track_loop(loop, view, out, level0, have_level0)) {
        ADD_FAILURE() << which << ": track_loop() declined";
        return host.pose;
      }
      Eigen::Matrix4d device;
      for (int k = 0; k < 16; ++k) device(k / 4, k % 4) = out[k];
      EXPECT_LE((device - host.pose).cwiseAbs().maxCoeff(), 1e-9) << which << ", " << what << ":\n"
                                                                   << device << "\nvs\n" << host.pose;
      EXPECT_EQ(have_level0, host.have_level0) << which << ", " << what;
      for (int i = 0; i < kfusion::Reduction::kSize && host.have_level0; ++i)
        EXPECT_NEAR(level0.sums[i], host.level0.sums[i], 1e-9 * std::fabs(host.level0.sums[i]))
            << which << ", " << what << ", sum " << i;
      return host.pose;
    };
    const Eigen::Matrix4d tracked = agree({{10, 5, 4}, 1e-5}, "SLAMBench's iterations");
    EXPECT_LE((tracked.topRightCorner<3, 1>() - start.topRightCorner<3, 1>()).norm(), 0.05) << which;
    EXPECT_GE((tracked - start).cwiseAbs().maxCoeff(), 1e-3) << which << ": ICP moved the pose";
    agree({{10, 5, 4}, 1e3}, "every level ending at its first step");
    agree({{0, 0, 0}, 1e-5}, "no iterations");
    agree({{2, 0, 3}, 1e-5}, "a level without iterations");
    // Interleaved with the host path: track() must still see cleared stop flags.
    kfusion::Reduction red{};
    b->track(0, kfusion::to_mat4f(start), view, red);
    EXPECT_GT(red.sums[kfusion::Reduction::kInliers], 0) << which << ": track() after track_loop()";
    std::vector<float> empty_vertex(rv.size(), 0), empty_normal(rn.size(), kfusion::kInvalidNormal);
    b->write_reference(empty_vertex.data(), empty_normal.data());
    const Eigen::Matrix4d stayed = agree({{10, 5, 4}, 1e-5}, "an empty reference");
    EXPECT_TRUE(stayed.isApprox(start, 0)) << which << ": every solve failed";
  }
}

// The kernels' portable code (no compiler built-ins: what Mali's and NVIDIA's compilers build)
// against the code PoCL takes (Clang's vector reductions and prefetching): the same maps,
// volume and sums, bit for bit, through every stage of two frames.
TEST_P(KernelAgreement, PortableKernelCodeGivesTheSameResults) {
  kfusion::OpenclBackend portable(setup_, kfusion::cl::DeviceChoice{}, [](int64_t) {}, kfusion::IntegrateVariant::kAuto,
                                  kfusion::KernelCode::kPortable);
  kfusion::OpenclBackend& native = *gpu_;
  const auto same = [&](MapKind kind, int level, size_t per_pixel, const char* what) {
    const auto a = map(native, kind, level, per_pixel), b = map(portable, kind, level, per_pixel);
    EXPECT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << what << " level " << level;
  };
  const kfusion::Mat4f pose = kfusion::to_mat4f(pose0_);
  for (int frame = 0; frame < 2; ++frame) {
    preprocess({&native, &portable}, static_cast<size_t>(frame));
    for (int l = 0; l < kfusion::kPyramidLevels; ++l) {
      same(MapKind::kDepth, l, 1, "depth");
      same(MapKind::kVertex, l, 3, "vertex");
      same(MapKind::kNormal, l, 3, "normal");
    }
    if (frame == 1) {  // ICP of frame 1 against frame 0's raycast
      const kfusion::Mat4f view = reference_view();
      for (int l = 0; l < kfusion::kPyramidLevels; ++l) {
        kfusion::Reduction a{}, b{};
        native.track(l, pose, view, a);
        portable.track(l, pose, view, b);
        EXPECT_GT(a.sums[kfusion::Reduction::kInliers], 0) << l;
        for (int i = 0; i < kfusion::Reduction::kSize; ++i) EXPECT_EQ(a.sums[i], b.sums[i]) << "level " << l << " sum " << i;
      }
    }
    native.integrate(pose);
    portable.integrate(pose);
    const size_t n = setup_.volume.voxels();
    std::vector<kfusion::Voxel> va(n), vb(n);
    native.read_volume(va.data());
    portable.read_volume(vb.data());
    EXPECT_EQ(std::memcmp(va.data(), vb.data(), n * sizeof(kfusion::Voxel)), 0) << "volume after frame " << frame;
    native.raycast(pose);
    portable.raycast(pose);
    same(MapKind::kRaycastVertex, 0, 3, "raycast vertex");
    same(MapKind::kRaycastNormal, 0, 3, "raycast normal");
  }
}

// The GPUs' kernel shapes on this device (KernelShapes::kGpu): track_reduce's strided steps one
// at a time, the raycast reading the voxels (no tsdf plane) with the block reach from the
// block_reach kernel, the column integration kernel. The boards' GPUs run this code; here it
// must give what the CPU-device shapes give: the same maps, ICP sums equal to rounding (other
// groupings of the same float additions), and the same raycast from the same volume.
TEST_P(KernelAgreement, GpuShapesGiveTheSameResults) {
  kfusion::OpenclBackend& native = *gpu_;
  if (!native.cpu_device()) GTEST_SKIP() << "a GPU: its shapes are the ones the other tests run";
  kfusion::OpenclBackend shaped(setup_, kfusion::cl::DeviceChoice{}, [](int64_t) {}, kfusion::IntegrateVariant::kAuto,
                                kfusion::KernelCode::kNative, kfusion::KernelShapes::kGpu);
  ASSERT_FALSE(shaped.integrates_rows());
  const kfusion::Mat4f pose = kfusion::to_mat4f(pose0_);
  const size_t n = setup_.volume.voxels();
  std::vector<kfusion::Voxel> volume(n);
  for (int frame = 0; frame < 2; ++frame) {
    preprocess({&native, &shaped}, static_cast<size_t>(frame));
    if (frame == 1) {  // ICP of frame 1 against frame 0's raycast
      const kfusion::Mat4f view = reference_view();
      for (int l = 0; l < kfusion::kPyramidLevels; ++l) {
        kfusion::Reduction a{}, b{};
        native.track(l, pose, view, a);
        shaped.track(l, pose, view, b);
        EXPECT_GT(a.sums[kfusion::Reduction::kInliers], 0) << l;
        for (int i = kfusion::Reduction::kInliers; i < kfusion::Reduction::kSize; ++i)
          EXPECT_EQ(a.sums[i], b.sums[i]) << "level " << l << " count " << i;
        kfusion::Vector6d xa, xb;
        ASSERT_TRUE(kfusion::solve_icp_step(a.sums, xa)) << l;
        ASSERT_TRUE(kfusion::solve_icp_step(b.sums, xb)) << l;
        EXPECT_LE((xa - xb).norm(), 1e-7 + 1e-4 * xa.norm()) << "level " << l;
      }
    }
    // Each integrates; then both raycast native's volume (the two integration kernels are
    // compared in IntegrationColumnKernel): plane or voxels, reach from the host or the kernel,
    // bit for bit the same maps.
    native.integrate(pose);
    shaped.integrate(pose);
    native.read_volume(volume.data());
    shaped.write_volume(volume.data());
    native.raycast(pose);
    shaped.raycast(pose);
    for (MapKind kind : {MapKind::kRaycastVertex, MapKind::kRaycastNormal}) {
      const auto a = map(native, kind, 0, 3), b = map(shaped, kind, 0, 3);
      EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << "raycast after frame " << frame;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, KernelAgreement, ::testing::Values(ImageSizeParam{320, 240}, ImageSizeParam{108, 84}),
                         [](const ::testing::TestParamInfo<ImageSizeParam>& p) {
                           return std::to_string(p.param.width) + "x" + std::to_string(p.param.height);
                         });

}  // namespace
}  // namespace slamperf::test
