// Point fusion on a synthetic map: an earlier keyframe's points and a new keyframe whose
// features see the same corners. A duplicate point made by the new keyframe is merged with
// the earlier one (the one more keyframes observe survives, in every keyframe that observed
// either), an unmatched feature gains the earlier point, and a point whose descriptor or
// position does not fit the feature is left alone.
#include "point_fuser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace slamperf::sparse_orb {
namespace {

const Camera kCamera(640, 480, 525, 525, 319.5, 239.5, 0);  // monocular
const ScaleLevels kLevels(8, 1.2);
constexpr int kCorners = 40;

Descriptor random_descriptor(std::mt19937& rng) {
  Descriptor d;
  for (auto& b : d) b = static_cast<uint8_t>(rng() & 0xff);
  return d;
}

Descriptor with_bits_flipped(Descriptor d, int bits) {
  for (int b = 0; b < bits; ++b) d[static_cast<size_t>(b / 8)] ^= static_cast<uint8_t>(1u << (b % 8));
  return d;
}

int count_of(const std::vector<int>& ids, int id) { return static_cast<int>(std::count(ids.begin(), ids.end(), id)); }

// Corners on a wall 3 m ahead; keyframe 0 and an older keyframe observe each corner's point
// (ids 0..kCorners-1); keyframe 2, one step to the side, is being made from `frame`, whose
// features see the same corners.
struct Scene {
  Map map;
  Frame frame;
  std::vector<Eigen::Vector3d> corners;
  std::vector<Descriptor> descriptors;

  Scene() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> x(-1.2, 1.2), y(-0.9, 0.9);
    for (int k = 0; k < kCorners; ++k) {
      corners.emplace_back(x(rng), y(rng), 3.0);
      descriptors.push_back(random_descriptor(rng));
    }
    KeyFrame older, first;
    older.id = 0;
    first.id = 1;
    older.T_cw.translation() = Eigen::Vector3d(0.1, 0, 0);
    for (int k = 0; k < kCorners; ++k) map.points.push_back(point_at(corners[static_cast<size_t>(k)], k, 2));
    for (KeyFrame* kf : {&older, &first})
      for (int k = 0; k < kCorners; ++k) {
        kf->points.push_back(k);
        kf->observations.push_back({});
      }
    map.keyframes = {older, first};

    KeyFrame current;
    current.id = 2;
    current.T_cw.translation() = Eigen::Vector3d(-0.05, 0, 0);
    frame.T_cw = current.T_cw;
    for (int k = 0; k < kCorners; ++k) {
      const Eigen::Vector2d px = kCamera.project(current.T_cw * corners[static_cast<size_t>(k)]);
      cv::KeyPoint key(static_cast<float>(px.x()), static_cast<float>(px.y()), 31.f, 0.f, 0.f, 0);
      frame.features.keys.push_back(key);
      frame.features.descriptors.push_back(with_bits_flipped(descriptors[static_cast<size_t>(k)], 10));
      frame.points.push_back(key.pt);
    }
    frame.depth.assign(kCorners, -1.f);
    frame.u_right.assign(kCorners, -1.f);
    frame.index(kCamera);
    map.keyframes.push_back(current);
  }

  MapPoint point_at(const Eigen::Vector3d& position, int corner, int observations) const {
    MapPoint p;
    p.position = position;
    p.descriptor = descriptors[static_cast<size_t>(corner)];
    p.normal = Eigen::Vector3d(0, 0, 1);
    p.max_distance = 3;  // seen at the finest level from 3 m and farther
    p.min_distance = 3 / kLevels.scale.back();
    p.observations = observations;
    return p;
  }

  // The new keyframe observes `id` at feature `feature`.
  void observe(int feature, int id) {
    KeyFrame& kf = map.keyframes.back();
    kf.points.push_back(id);
    kf.observations.push_back(observed_at(frame, static_cast<size_t>(feature)));
    frame.map_point[static_cast<size_t>(feature)] = id;
  }
  // A second point for corner k, made by the new keyframe (a little off the first).
  int duplicate(int k, int observations = 1) {
    const int id = static_cast<int>(map.points.size());
    map.points.push_back(point_at(corners[static_cast<size_t>(k)] + Eigen::Vector3d(0.002, -0.001, 0.01), k, observations));
    observe(k, id);
    return id;
  }
};

TEST(PointFusion, MergesDuplicatesIntoTheBetterObservedPoint) {
  Scene s;
  std::vector<int> dups;
  for (int k = 0; k < 10; ++k) dups.push_back(s.duplicate(k));
  for (int k = 10; k < kCorners; ++k) s.observe(k, k);  // tracked: already the earlier point
  PointFuser fuser({}, kCamera, kLevels);
  EXPECT_EQ(fuser.fuse(s.map, s.frame), 10);
  for (int k = 0; k < 10; ++k) {
    const MapPoint& dup = s.map.points[static_cast<size_t>(dups[static_cast<size_t>(k)])];
    EXPECT_TRUE(dup.bad);
    EXPECT_EQ(dup.merged_into, k);
    EXPECT_EQ(PointFuser::resolve(s.map, dups[static_cast<size_t>(k)]), k);
    EXPECT_EQ(s.map.points[static_cast<size_t>(k)].observations, 3) << "corner " << k;
    EXPECT_EQ(s.frame.map_point[static_cast<size_t>(k)], k);
  }
  const KeyFrame& kf = s.map.keyframes.back();
  ASSERT_EQ(kf.points.size(), static_cast<size_t>(kCorners));
  ASSERT_EQ(kf.observations.size(), kf.points.size());
  for (int k = 0; k < kCorners; ++k) EXPECT_EQ(count_of(kf.points, k), 1) << "corner " << k;
}

TEST(PointFusion, TheMoreObservedDuplicateReplacesTheEarlierPointEverywhere) {
  Scene s;
  const int dup = s.duplicate(0, 5);  // say, matched by more keyframes than the earlier point
  PointFuser fuser({}, kCamera, kLevels);
  fuser.fuse(s.map, s.frame);
  EXPECT_TRUE(s.map.points[0].bad);
  EXPECT_EQ(PointFuser::resolve(s.map, 0), dup);
  EXPECT_FALSE(s.map.points[static_cast<size_t>(dup)].bad);
  EXPECT_EQ(s.map.points[static_cast<size_t>(dup)].observations, 3);  // the three keyframes observing either
  for (const KeyFrame& kf : s.map.keyframes) {
    EXPECT_EQ(count_of(kf.points, 0), 0) << "keyframe " << kf.id;
    EXPECT_EQ(count_of(kf.points, dup), 1) << "keyframe " << kf.id;
    EXPECT_EQ(kf.points.size(), kf.observations.size());
  }
}

TEST(PointFusion, AnUnmatchedFeatureGainsTheEarlierPoint) {
  Scene s;  // the new keyframe observes nothing yet
  PointFuser fuser({}, kCamera, kLevels);
  EXPECT_EQ(fuser.fuse(s.map, s.frame), kCorners);
  const KeyFrame& kf = s.map.keyframes.back();
  ASSERT_EQ(kf.points.size(), static_cast<size_t>(kCorners));
  for (int k = 0; k < kCorners; ++k) {
    EXPECT_EQ(s.frame.map_point[static_cast<size_t>(k)], k);
    EXPECT_EQ(s.map.points[static_cast<size_t>(k)].observations, 3);
    EXPECT_FALSE(s.map.points[static_cast<size_t>(k)].bad);
  }
  // Each keyframe's observation is where the feature was seen.
  for (size_t j = 0; j < kf.points.size(); ++j) {
    const auto f = static_cast<size_t>(kf.points[j]);
    EXPECT_FLOAT_EQ(kf.observations[j].u, s.frame.points[f].x);
    EXPECT_FLOAT_EQ(kf.observations[j].v, s.frame.points[f].y);
  }
}

TEST(PointFusion, LeavesPointsThatDoNotFitAlone) {
  Scene s;
  // Corner 0's earlier point carries another descriptor; corner 1's lies 10 cm off its corner
  // (about 17 px at 3 m, beyond the search radius); corner 2's is behind the new keyframe.
  s.map.points[0].descriptor = with_bits_flipped(s.descriptors[0], 80);
  s.map.points[1].position += Eigen::Vector3d(0.1, 0, 0);
  s.map.points[2].position.z() = -1;
  PointFuser fuser({}, kCamera, kLevels);
  EXPECT_EQ(fuser.fuse(s.map, s.frame), kCorners - 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(s.frame.map_point[static_cast<size_t>(k)], -1) << "corner " << k;
    EXPECT_EQ(s.map.points[static_cast<size_t>(k)].observations, 2) << "corner " << k;
  }
}

TEST(PointFusion, WindowZeroTurnsItOff) {
  Scene s;
  s.duplicate(0);
  PointFuser fuser({.window = 0}, kCamera, kLevels);
  EXPECT_EQ(fuser.fuse(s.map, s.frame), 0);
  EXPECT_FALSE(s.map.points[0].bad);
  EXPECT_EQ(s.map.keyframes.back().points.size(), 1u);
}

}  // namespace
}  // namespace slamperf::sparse_orb
