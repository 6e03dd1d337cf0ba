// kfusion-cpp's raycast: the 16-ray AVX-512 march (cpu/raycast_packets.h) against the one-ray
// march_ray() on whole raycasts of a real volume, bit for bit, from the poses it was integrated
// from and from poses where rays leave, miss or enter the volume, and along its faces. Skips,
// saying so, where the CPU (or build) has no AVX-512. And the empty-space reach the 16-ray
// march skips by (core/block_reach.h) against distances counted one block pair at a time.
#include "block_reach.h"
#include "cpu_backend.h"
#include "pose_math.h"
#include "tests/kfusion/scene_backend_setup.h"
#include "tests/kfusion/synthetic_scene.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

namespace slamperf::test {
namespace {

TEST(PacketRaycast, SameMapsAsTheOneRayMarch) {
  SequenceOptions opt;
  opt.frames = 6;
  opt.sweep_fraction = 0.2;
  opt.kinect_noise = true;
  const SyntheticSequence seq = make_room_sequence(opt);
  const kfusion::BackendSetup setup = backend_setup_for(seq.camera, {{128, 128, 128}, {4.8f, 4.8f, 4.8f}});
  kfusion::CpuBackend one(setup), packets(setup);
  ASSERT_TRUE(one.set_raycast_packets(false));
  if (!packets.set_raycast_packets(true)) GTEST_SKIP() << "this CPU (or build) has no AVX-512: no 16-ray march to compare";
  const Eigen::Vector3d start(2.4, 2.4, 1.2);
  std::vector<Eigen::Matrix4d> poses;
  for (size_t f = 0; f < seq.depth.size(); ++f) {
    Eigen::Matrix4d pose = seq.poses[f];
    pose.topRightCorner<3, 1>() += start;
    one.preprocess(seq.depth[f].data(), static_cast<size_t>(seq.camera.width),
                   static_cast<float>(1.0 / seq.camera.depth_scale));
    one.integrate(kfusion::to_mat4f(pose));
    poses.push_back(pose);
  }
  std::vector<kfusion::Voxel> volume(setup.volume.voxels());
  one.read_volume(volume.data());
  packets.write_volume(volume.data());  // the same volume and occupancy
  // Also: turned towards a corner, outside the volume looking in, and at its edge looking out.
  const Eigen::Vector3d centres[3] = {{2.4, 2.4, 1.2}, {2.4, 2.4, -1.0}, {0.05, 4.7, 2.4}};
  const Eigen::Vector3d axes[3] = {{1, 1, 0}, {0, 1, 0}, {0, 1, 0}};
  const double angles[3] = {2.3, 0.0, 1.6};
  for (int c = 0; c < 3; ++c) {
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angles[c], axes[c].normalized()).toRotationMatrix();
    pose.topRightCorner<3, 1>() = centres[c];
    poses.push_back(pose);
  }
  const size_t n = setup.compute.pixels() * 3;
  size_t hits = 0, misses = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    std::vector<float> v[2] = {std::vector<float>(n), std::vector<float>(n)};
    std::vector<float> nrm[2] = {std::vector<float>(n), std::vector<float>(n)};
    kfusion::CpuBackend* b[2] = {&one, &packets};
    for (int k = 0; k < 2; ++k) {
      b[k]->raycast(kfusion::to_mat4f(poses[i]));
      b[k]->read_map(kfusion::MapKind::kRaycastVertex, 0, v[k].data());
      b[k]->read_map(kfusion::MapKind::kRaycastNormal, 0, nrm[k].data());
    }
    EXPECT_EQ(std::memcmp(v[0].data(), v[1].data(), n * sizeof(float)), 0) << "vertex map, pose " << i;
    EXPECT_EQ(std::memcmp(nrm[0].data(), nrm[1].data(), n * sizeof(float)), 0) << "normal map, pose " << i;
    for (size_t p = 0; p < n; p += 3) (nrm[0][p] == kfusion::kInvalidNormal ? misses : hits) += 1;
  }
  // Both outcomes occur, plenty of each.
  EXPECT_GT(hits, setup.compute.pixels() * 3);
  EXPECT_GT(misses, setup.compute.pixels() / 2);

  // Rays along a volume face: with the principal point on a pixel, the centre column's and row's
  // directions have an exact 0 along x and y, and from a camera on the faces x = 0 and y = dim
  // the ray-box test takes 0 * inf = NaN there, which std::fmin / std::fmax skip: those rays
  // get no interval and miss. In a volume holding a plane across the whole box (at z = 3.5 m,
  // up to its faces), every other ray that enters hits it, so a set-up that let a NaN through
  // would show as hits on the centre row or column.
  kfusion::BackendSetup on_pixel = setup;
  on_pixel.k[0].cx = 160;
  on_pixel.k[0].cy = 120;
  kfusion::CpuBackend one_face(on_pixel), packets_face(on_pixel);
  ASSERT_TRUE(one_face.set_raycast_packets(false));
  ASSERT_TRUE(packets_face.set_raycast_packets(true));
  const kfusion::VolumeShape& vs = setup.volume;
  std::vector<kfusion::Voxel> plane(vs.voxels());
  for (int z = 0; z < vs.res[2]; ++z) {
    const float zc = (static_cast<float>(z) + 0.5f) * vs.voxel_size(2);
    const float sdf = std::clamp((3.5f - zc) / setup.mu, -1.0f, 1.0f);
    const kfusion::Voxel v{static_cast<int16_t>(sdf * kfusion::kTsdfScale), 1};
    std::fill_n(plane.begin() + static_cast<ptrdiff_t>(vs.res[0]) * vs.res[1] * z, vs.res[0] * vs.res[1], v);
  }
  one_face.write_volume(plane.data());
  packets_face.write_volume(plane.data());
  Eigen::Matrix4d face_pose = Eigen::Matrix4d::Identity();  // looking along +z
  face_pose.topRightCorner<3, 1>() = Eigen::Vector3d(0.0, 4.8, 2.0);
  std::vector<float> v[2] = {std::vector<float>(n), std::vector<float>(n)};
  std::vector<float> nrm[2] = {std::vector<float>(n), std::vector<float>(n)};
  kfusion::CpuBackend* b[2] = {&one_face, &packets_face};
  for (int k = 0; k < 2; ++k) {
    b[k]->raycast(kfusion::to_mat4f(face_pose));
    b[k]->read_map(kfusion::MapKind::kRaycastVertex, 0, v[k].data());
    b[k]->read_map(kfusion::MapKind::kRaycastNormal, 0, nrm[k].data());
  }
  EXPECT_EQ(std::memcmp(v[0].data(), v[1].data(), n * sizeof(float)), 0) << "vertex map, rays along the faces";
  EXPECT_EQ(std::memcmp(nrm[0].data(), nrm[1].data(), n * sizeof(float)), 0) << "normal map, rays along the faces";
  const int W = on_pixel.compute.width;
  size_t face_hits = 0;
  for (size_t p = 0; p < n / 3; ++p) face_hits += nrm[0][3 * p] != kfusion::kInvalidNormal;
  EXPECT_GT(face_hits, setup.compute.pixels() / 5);  // the quarter of the rays that enter
  EXPECT_EQ(nrm[0][3 * (120 * static_cast<size_t>(W) + 200)], kfusion::kInvalidNormal);  // along y = dim
  EXPECT_EQ(nrm[0][3 * (60 * static_cast<size_t>(W) + 160)], kfusion::kInvalidNormal);   // along x = 0
  EXPECT_NE(nrm[0][3 * (60 * static_cast<size_t>(W) + 200)], kfusion::kInvalidNormal);   // inside: hits
}

// Every block's reach is its Chebyshev distance (in blocks) to the nearest occupied block,
// capped at kMaxBlockReach: on a grid with different sizes along each axis (lines and slices of
// different lengths, so a pass that wrapped from one line or slice into the next would show),
// with sparse occupancy, none, and one occupied corner block.
TEST(BlockReach, IsTheCappedChebyshevDistanceToAnOccupiedBlock) {
  const kfusion::VolumeShape vol{{96, 72, 40}, {1.2f, 0.9f, 0.5f}};  // 12 x 9 x 5 blocks
  const kfusion::BlockGrid g(vol);
  ASSERT_EQ(g.n[0], 12);
  ASSERT_EQ(g.n[2], 5);
  std::mt19937 rng(7);
  for (int variant = 0; variant < 3; ++variant) {
    std::vector<uint8_t> occupied(g.bytes(), 0);
    if (variant == 0)
      for (size_t b = 0; b < g.blocks(); ++b) occupied[b] = rng() % 40 == 0;
    if (variant == 2) occupied[g.blocks() - 1] = 1;  // the far corner block only
    kfusion::BlockReach reach;
    reach.compute(occupied.data(), g);
    ASSERT_EQ(reach.reach.size(), g.blocks() + kfusion::kTailBytes);
    for (int z = 0; z < g.n[2]; ++z)
      for (int y = 0; y < g.n[1]; ++y)
        for (int x = 0; x < g.n[0]; ++x) {
          int want = kfusion::kMaxBlockReach;
          for (int qz = 0; qz < g.n[2]; ++qz)
            for (int qy = 0; qy < g.n[1]; ++qy)
              for (int qx = 0; qx < g.n[0]; ++qx)
                if (occupied[static_cast<size_t>(qx + g.n[0] * (qy + g.n[1] * qz))])
                  want = std::min(want, std::max({std::abs(x - qx), std::abs(y - qy), std::abs(z - qz)}));
          const size_t b = static_cast<size_t>(x + g.n[0] * (y + g.n[1] * z));
          ASSERT_EQ(reach.reach[b], want) << "variant " << variant << ", block " << x << " " << y << " " << z;
        }
    for (size_t i = g.blocks(); i < reach.reach.size(); ++i) EXPECT_EQ(reach.reach[i], 0);
  }
}

}  // namespace
}  // namespace slamperf::test
