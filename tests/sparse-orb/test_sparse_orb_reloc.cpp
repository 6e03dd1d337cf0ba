// Relocalisation: PnP in RANSAC against the true pose of a synthetic scene (exact, with 30 %
// outliers, with pixel noise); the relocaliser on a synthetic map (keyframes, points with
// descriptors) for a frame far from every keyframe, and its refusal of a frame that matches
// nothing or too little; the tracker on synthetic frames through a loss: lost while frames are
// blank, no keyframe made, relocalised when the camera reappears far from the prediction, and
// re-anchored instead after reloc-frames lost frames.
#include "relocaliser.h"
#include "tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace slamperf::sparse_orb {
namespace {

const Camera kCamera(640, 480, 525, 525, 319.5, 239.5, 0.08);

Eigen::Isometry3d pose(double angle, const Eigen::Vector3d& axis, const Eigen::Vector3d& centre) {
  // Camera at `centre` (world), turned by `angle` about `axis`: T_cw.
  Eigen::Isometry3d T_wc = Eigen::Isometry3d::Identity();
  T_wc.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T_wc.translation() = centre;
  return T_wc.inverse();
}

double rotation_error_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle() * 180 / M_PI;
}
double centre_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.inverse().translation() - b.inverse().translation()).norm();
}

Eigen::Vector3d random_point(std::mt19937& rng) {
  std::uniform_real_distribution<double> x(-2, 2), y(-1.5, 1.5), z(3, 6);
  return {x(rng), y(rng), z(rng)};
}

struct Correspondences {
  std::vector<cv::Point3d> world;
  std::vector<cv::Point2d> pixels;
};

// 200 points in view of `T_cw`; a share `outliers` of them seen at random pixels, the others at
// their projection plus Gaussian noise of `noise_px`.
Correspondences scene(const Eigen::Isometry3d& T_cw, double outliers, double noise_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1), u(0, kCamera.width), v(0, kCamera.height);
  std::normal_distribution<double> noise(0, noise_px > 0 ? noise_px : 1);
  Correspondences c;
  const Eigen::Isometry3d T_wc = T_cw.inverse();
  while (c.world.size() < 200) {
    const Eigen::Vector3d pc = random_point(rng);  // in the camera
    const Eigen::Vector2d px = kCamera.project(pc);
    if (!kCamera.in_image(px.x(), px.y())) continue;
    const Eigen::Vector3d pw = T_wc * pc;
    c.world.emplace_back(pw.x(), pw.y(), pw.z());
    if (unit(rng) < outliers) c.pixels.emplace_back(u(rng), v(rng));
    else if (noise_px > 0) c.pixels.emplace_back(px.x() + noise(rng), px.y() + noise(rng));
    else c.pixels.emplace_back(px.x(), px.y());
  }
  return c;
}

const Eigen::Isometry3d kTruth = pose(0.4, {0.3, 1, -0.2}, {0.5, -0.3, 1.2});

struct PnpResult {
  bool solved = false;
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();
  std::vector<int> inliers;
  double centre_error = 0, rotation_error_deg = 0;  // against kTruth
};

PnpResult solve(const Correspondences& c) {
  PnpResult r;
  r.solved = solve_pnp_ransac(c.world, c.pixels, kCamera, {}, r.T_cw, r.inliers);
  r.centre_error = centre_error(r.T_cw, kTruth);
  r.rotation_error_deg = rotation_error_deg(r.T_cw, kTruth);
  return r;
}

TEST(SparseOrbPnp, RecoversTheTruePoseFromExactCorrespondences) {
  const Correspondences c = scene(kTruth, 0, 0, 1);
  const PnpResult r = solve(c);
  ASSERT_TRUE(r.solved);
  EXPECT_EQ(r.inliers.size(), c.world.size());
  EXPECT_LT(r.centre_error, 1e-6);
  EXPECT_LT(r.rotation_error_deg, 1e-6);
}

TEST(SparseOrbPnp, RejectsThirtyPercentOutliers) {
  const PnpResult r = solve(scene(kTruth, 0.3, 0, 2));
  ASSERT_TRUE(r.solved);
  EXPECT_GE(r.inliers.size(), 120u);
  EXPECT_LE(r.inliers.size(), 150u);
  EXPECT_LT(r.centre_error, 1e-6);
  EXPECT_LT(r.rotation_error_deg, 1e-6);
}

TEST(SparseOrbPnp, StaysWithinMillimetresWithOutliersAndPixelNoise) {
  // Points 3 to 6 m away: 0.5 px is 3 to 6 mm of lateral position each.
  const PnpResult r = solve(scene(kTruth, 0.3, 0.5, 3));
  ASSERT_TRUE(r.solved);
  EXPECT_GE(r.inliers.size(), 120u);
  EXPECT_LT(r.centre_error, 0.01);
  EXPECT_LT(r.rotation_error_deg, 0.2);
  std::printf("[ sparse-orb ] PnP RANSAC, 30 %% outliers, 0.5 px noise: %.2f mm, %.3f deg\n", r.centre_error * 1e3,
              r.rotation_error_deg);
}

TEST(SparseOrbPnp, RefusesTooFewCorrespondences) {
  Correspondences c = scene(kTruth, 0, 0, 4);
  c.world.resize(5);
  c.pixels.resize(5);
  EXPECT_FALSE(solve(c).solved);
}

// A map of 600 points with random descriptors, seen by five keyframes along a 40 cm line.
struct SyntheticMap {
  Map map;
  std::vector<Eigen::Isometry3d> keyframe_poses;

  explicit SyntheticMap(const ScaleLevels& levels) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int k = 0; k < 5; ++k) keyframe_poses.push_back(pose(0, {0, 1, 0}, {0.1 * k, 0, 0}));
    for (int i = 0; i < 600; ++i) {
      MapPoint p;
      p.position = random_point(rng);
      for (auto& b : p.descriptor) b = static_cast<uint8_t>(byte(rng));
      const Eigen::Vector3d ray = p.position;  // from the first keyframe
      p.normal = ray.normalized();
      p.max_distance = ray.norm() * levels.scale[2];
      p.min_distance = p.max_distance / levels.scale.back();
      map.points.push_back(p);
    }
    for (int k = 0; k < 5; ++k) {
      KeyFrame kf;
      kf.id = k;
      kf.T_cw = keyframe_poses[static_cast<size_t>(k)];
      for (size_t i = 0; i < map.points.size(); ++i) {
        const Eigen::Vector3d pc = kf.T_cw * map.points[i].position;
        const Eigen::Vector2d px = kCamera.project(pc);
        if (pc.z() > 0 && kCamera.in_image(px.x(), px.y())) kf.points.push_back(static_cast<int>(i));
      }
      kf.tracked = static_cast<int>(kf.points.size());
      map.keyframes.push_back(kf);
    }
  }
};

// What a camera at `T_cw` sees of `map`: each point in view as a feature at its projection
// (0.5 px noise, level 0..2) with its descriptor a few bits off and, for every other one, a
// depth; a fifth of them with a foreign descriptor (outliers); 300 features matching nothing.
Frame query_frame(const Map& map, const Eigen::Isometry3d& T_cw, bool matching, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 0.5);
  std::uniform_int_distribution<int> byte(0, 255), bit(0, 255), level(0, 2);
  std::uniform_real_distribution<double> unit(0, 1), u(0, kCamera.width - 1), v(0, kCamera.height - 1);
  Frame f;
  auto add = [&](double x, double y, const Descriptor& d, double depth) {
    cv::KeyPoint k(static_cast<float>(x), static_cast<float>(y), 31, -1, 0, level(rng));
    f.features.keys.push_back(k);
    f.features.descriptors.push_back(d);
    f.points.push_back(k.pt);
    f.depth.push_back(static_cast<float>(depth));
    f.u_right.push_back(depth > 0 ? static_cast<float>(x - kCamera.bf / depth) : -1.f);
  };
  auto random_descriptor = [&] {
    Descriptor d;
    for (auto& b : d) b = static_cast<uint8_t>(byte(rng));
    return d;
  };
  for (size_t i = 0; i < map.points.size(); ++i) {
    const Eigen::Vector3d pc = T_cw * map.points[i].position;
    const Eigen::Vector2d px = kCamera.project(pc);
    if (pc.z() <= 0 || !kCamera.in_image(px.x(), px.y())) continue;
    Descriptor d = map.points[i].descriptor;
    for (int b = 0; b < 12; ++b) {
      const int k = bit(rng);
      d[static_cast<size_t>(k / 8)] ^= static_cast<uint8_t>(1 << (k % 8));
    }
    if (!matching || unit(rng) < 0.2) d = random_descriptor();
    const double x = std::clamp(px.x() + noise(rng), 0.0, kCamera.width - 1.0);
    const double y = std::clamp(px.y() + noise(rng), 0.0, kCamera.height - 1.0);
    add(x, y, d, i % 2 ? pc.z() * (1 + 0.002 * noise(rng)) : -1);
  }
  for (int i = 0; i < 300; ++i) add(u(rng), v(rng), random_descriptor(), -1);
  f.index(kCamera);
  return f;
}

TEST(SparseOrbRelocaliser, FindsAFrameFarFromTheLastKeyframe) {
  const ScaleLevels levels(8, 1.2);
  const TrackingConfig config;
  SyntheticMap m(levels);
  // 60 cm behind the first keyframe, 25 cm off the keyframes' line, turned 12 degrees.
  const Eigen::Isometry3d truth = pose(12 * M_PI / 180, {0.2, 1, 0.1}, {-0.6, 0.25, -0.3});
  Frame frame = query_frame(m.map, truth, true, 11);
  Relocaliser relocaliser(config, kCamera, levels);
  const int inliers = relocaliser.relocalise(frame, m.map, 100);
  ASSERT_GE(inliers, config.reloc_min_inliers);
  EXPECT_LT(centre_error(frame.T_cw, truth), 0.003);
  EXPECT_LT(rotation_error_deg(frame.T_cw, truth), 0.1);
  // Every accepted match is the point the feature was made from.
  int wrong = 0;
  for (size_t i = 0; i < frame.size(); ++i) {
    if (frame.map_point[i] < 0 || frame.outlier[i]) continue;
    const Eigen::Vector2d px = kCamera.project(truth * m.map.points[static_cast<size_t>(frame.map_point[i])].position);
    if ((px - Eigen::Vector2d(frame.points[i].x, frame.points[i].y)).norm() > 3) ++wrong;
  }
  EXPECT_EQ(wrong, 0);
  std::printf("[ sparse-orb ] relocalised with %d inliers: %.2f mm, %.4f deg off\n", inliers,
              centre_error(frame.T_cw, truth) * 1e3, rotation_error_deg(frame.T_cw, truth));
}

TEST(SparseOrbRelocaliser, RefusesAFrameThatMatchesNothingAndLeavesItUnmatched) {
  const ScaleLevels levels(8, 1.2);
  const TrackingConfig config;
  SyntheticMap m(levels);
  Frame frame = query_frame(m.map, pose(0, {0, 1, 0}, {0.2, 0, 0}), false, 12);
  Relocaliser relocaliser(config, kCamera, levels);
  EXPECT_EQ(relocaliser.relocalise(frame, m.map, 100), 0);
  for (size_t i = 0; i < frame.size(); ++i) EXPECT_EQ(frame.map_point[i], -1);
}

TEST(SparseOrbRelocaliser, NeedsTheConfiguredInliers) {
  const ScaleLevels levels(8, 1.2);
  TrackingConfig config;
  config.reloc_min_inliers = 10000;  // more than the frame has features
  SyntheticMap m(levels);
  Frame frame = query_frame(m.map, pose(0, {0, 1, 0}, {0.2, 0, 0}), true, 13);
  Relocaliser relocaliser(config, kCamera, levels);
  EXPECT_EQ(relocaliser.relocalise(frame, m.map, 100), 0);
}



// The tracker on synthetic frames: a world of 2000 points with descriptors; a frame sees each
// point in view as a feature at its projection (0.3 px noise), its descriptor 8 bits off, with
// its depth (RGB-D). A blank frame has no feature.
class SyntheticWorld {
 public:
  SyntheticWorld() {
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> x(-3, 3), y(-2, 2), z(3, 7);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int i = 0; i < 2000; ++i) {
      points_.emplace_back(x(rng), y(rng), z(rng));
      Descriptor d;
      for (auto& b : d) b = static_cast<uint8_t>(byte(rng));
      descriptors_.push_back(d);
    }
  }

  Frame frame_at(const Eigen::Isometry3d& T_cw, unsigned seed) const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0, 0.3);
    std::uniform_int_distribution<int> bit(0, 255);
    Frame f;
    for (size_t i = 0; i < points_.size(); ++i) {
      const Eigen::Vector3d pc = T_cw * points_[i];
      const Eigen::Vector2d px = kCamera.project(pc);
      if (pc.z() <= 0 || !kCamera.in_image(px.x() + 1, px.y() + 1) || !kCamera.in_image(px.x() - 1, px.y() - 1))
        continue;
      Descriptor d = descriptors_[i];
      for (int b = 0; b < 8; ++b) {
        const int k = bit(rng);
        d[static_cast<size_t>(k / 8)] ^= static_cast<uint8_t>(1 << (k % 8));
      }
      const cv::KeyPoint k(static_cast<float>(px.x() + noise(rng)), static_cast<float>(px.y() + noise(rng)), 31);
      f.features.keys.push_back(k);
      f.features.descriptors.push_back(d);
      f.points.push_back(k.pt);
      f.depth.push_back(static_cast<float>(pc.z()));
      f.u_right.push_back(static_cast<float>(k.pt.x - kCamera.bf / pc.z()));
    }
    f.index(kCamera);
    return f;
  }

  static Frame blank() {
    Frame f;
    f.index(kCamera);
    return f;
  }

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<Descriptor> descriptors_;
};

// Tracks `frame` as the plugin does: track, keyframe decision, finish.
slamperf_tracking_status step(Tracker& tracker, Frame frame, Eigen::Isometry3d& T_cw) {
  const slamperf_tracking_status status = tracker.track(frame).status;
  if (tracker.wants_keyframe(frame)) tracker.insert_keyframe(frame);
  T_cw = frame.T_cw;
  tracker.finish(frame);
  return status;
}

// The camera 2 cm a frame along x for 10 frames, then `blank` frames without features, then
// moved on to 60 cm and turned 10 degrees (the prediction 34 cm behind), then on 2 cm a frame.
struct LossRun {
  std::vector<slamperf_tracking_status> status;
  std::vector<double> error;  // camera centre against the truth, m
  std::vector<size_t> keyframes;
};

// threads 1: local BA inline, the same run every time.
LossRun run_with_loss(TrackingConfig config, int blank, int threads = 1) {
  config.threads = threads;
  const ScaleLevels levels(8, 1.2);
  const SyntheticWorld world;
  Tracker tracker(config, kCamera, levels);
  LossRun run;
  auto record = [&](slamperf_tracking_status s, const Eigen::Isometry3d& T, const Eigen::Isometry3d* truth) {
    run.status.push_back(s);
    run.error.push_back(truth ? centre_error(T, *truth) : -1);
    run.keyframes.push_back(tracker.map().keyframes.size());
  };
  Eigen::Isometry3d T;
  unsigned seed = 100;
  for (int k = 0; k < 10; ++k) {
    const Eigen::Isometry3d truth = pose(0, {0, 1, 0}, {0.02 * k, 0, 0});
    record(step(tracker, world.frame_at(truth, seed++), T), T, &truth);
  }
  for (int k = 0; k < blank; ++k) record(step(tracker, SyntheticWorld::blank(), T), T, nullptr);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Isometry3d truth = pose(10 * M_PI / 180, {0, 1, 0}, {0.6 + 0.02 * k, 0, 0});
    record(step(tracker, world.frame_at(truth, seed++), T), T, &truth);
  }
  tracker.wait_mapping();
  return run;
}

TEST(SparseOrbTracker, KeepsTryingWhileLostAndRelocalisesWithoutReanchoring) {
  const TrackingConfig config;  // reloc-frames 30
  const LossRun run = run_with_loss(config, 3);
  ASSERT_EQ(run.status.size(), 17u);
  for (size_t k = 0; k < 10; ++k) EXPECT_EQ(run.status[k], SLAMPERF_TRACKING_OK) << k;
  for (size_t k = 10; k < 13; ++k) {
    EXPECT_EQ(run.status[k], SLAMPERF_TRACKING_LOST) << k;
    EXPECT_EQ(run.keyframes[k], run.keyframes[9]) << "a keyframe made while lost, frame " << k;
  }
  for (size_t k = 13; k < 17; ++k) {
    EXPECT_EQ(run.status[k], SLAMPERF_TRACKING_OK) << k;
    EXPECT_LT(run.error[k], 0.01) << k;  // before the loss: up to 4 mm (the map's own error)
  }
  std::printf("[ sparse-orb ] relocalised after 3 blank frames: %.2f mm, then %.2f mm\n", run.error[13] * 1e3,
              run.error[16] * 1e3);
}

TEST(SparseOrbTracker, ReanchorsAfterRelocFramesLostFrames) {
  TrackingConfig config;
  config.reloc_frames = 1;
  const LossRun run = run_with_loss(config, 3);
  ASSERT_EQ(run.status.size(), 17u);
  EXPECT_EQ(run.status[10], SLAMPERF_TRACKING_LOST);
  EXPECT_EQ(run.keyframes[10], run.keyframes[9]);  // the first lost frame: no keyframe
  EXPECT_EQ(run.keyframes[11], run.keyframes[9] + 1);  // the second: the map re-anchors
}

TEST(SparseOrbTracker, TracksAndRelocalisesWithLocalBaInTheMappingThread) {
  // threads 2: each keyframe's local BA runs beside tracking, the map shared under its lock.
  const LossRun run = run_with_loss(TrackingConfig(), 3, 2);
  ASSERT_EQ(run.status.size(), 17u);
  for (size_t k : {0u, 1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 13u, 14u, 15u, 16u}) {
    EXPECT_EQ(run.status[k], SLAMPERF_TRACKING_OK) << k;
    EXPECT_LT(run.error[k], 0.01) << k;
  }
}

}  // namespace
}  // namespace slamperf::sparse_orb
