// Rendering and sensor models: geometry of the depth, depth range, ICP-suitable geometry,
// feature-rich texture, Kinect noise statistics.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "runner/generate/renderer.h"
#include "runner/generate/sensor_models.h"
#include "runner/generate/trajectory.h"

using namespace slamperf::generate;
using Eigen::Vector3d;

namespace {

PinholeCamera camera(int width, int height) {
  const double s = width / 640.0;
  return {width, height, 525 * s, 525 * s, (width - 1) / 2.0, (height - 1) / 2.0};
}

Vector3d back_project(const PinholeCamera& c, int u, int v, double z) {
  return {(u - c.cx) / c.fx * z, (v - c.cy) / c.fy * z, z};
}

}  // namespace

TEST(GenerateRender, BackProjectedDepthLiesOnTheScene) {
  const Scene scene = Scene::room(3);
  const auto traj = make_trajectory("sweep", 10.0);
  const PinholeCamera cam = camera(160, 120);
  RenderedView view;
  for (double t : {0.0, 2.5, 5.0, 7.5, 10.0}) {
    const MotionState m = traj->at(t);
    render_view(scene, cam, m.R_world_body, m.p_world, view);
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u) {
        const float z = view.depth[static_cast<size_t>(v * cam.width + u)];
        ASSERT_GT(z, 0.0f) << "the room is closed: every pixel sees a surface";
        const Vector3d p = m.R_world_body * back_project(cam, u, v, z) + m.p_world;
        ASSERT_LT(scene.distance_to_surface(p), 1e-5) << "t=" << t << " u=" << u << " v=" << v;
      }
  }
}

// KinectFusion works with depth in 0.4-4 m; the sweep keeps nearly all pixels there.
TEST(GenerateRender, SweepDepthStaysInsideKinectFusionRange) {
  const Scene scene = Scene::room(1);
  const auto traj = make_trajectory("sweep", 10.0);
  const PinholeCamera cam = camera(80, 60);
  RenderedView view;
  double worst = 1.0;
  for (int frame = 0; frame < 300; ++frame) {
    const MotionState m = traj->at(10.0 * frame / 299);
    render_view(scene, cam, m.R_world_body, m.p_world, view);
    int inside = 0;
    for (float z : view.depth) inside += (z >= 0.4f && z <= 4.0f);
    worst = std::min(worst, inside / static_cast<double>(view.depth.size()));
  }
  EXPECT_GE(worst, 0.95);
}

// Point-to-plane ICP needs normals in three independent directions in every frame.
TEST(GenerateRender, EveryFrameConstrainsAllTranslations) {
  const Scene scene = Scene::room(1);
  for (const auto& name : trajectory_names()) {
    const auto traj = make_trajectory(name, 10.0);
    const PinholeCamera cam = camera(80, 60);
    double worst = 1.0;
    int worst_frame = -1;
    for (int frame = 0; frame < 300; frame += 3) {
      const MotionState m = traj->at(10.0 * frame / 299);
      Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
      int n = 0;
      for (int v = 0; v < cam.height; ++v)
        for (int u = 0; u < cam.width; ++u) {
          SurfaceHit hit;
          const Vector3d d = m.R_world_body * back_project(cam, u, v, 1.0);
          if (!scene.intersect(m.p_world, d, hit)) continue;
          scatter += hit.normal * hit.normal.transpose();
          ++n;
        }
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter / n);
      if (eig.eigenvalues()[0] < worst) worst = eig.eigenvalues()[0], worst_frame = frame;
    }
    EXPECT_GE(worst, 0.02) << name << " frame " << worst_frame;
  }
}

TEST(GenerateRender, TextureGivesOrbFeaturesAcrossTheImage) {
  const Scene scene = Scene::room(1);
  const auto traj = make_trajectory("sweep", 10.0);
  const PinholeCamera cam = camera(640, 480);
  RenderedView view;
  std::vector<uint8_t> grey;
  auto orb = cv::ORB::create(1000);
  for (double t : {0.0, 5.0, 10.0}) {
    const MotionState m = traj->at(t);
    render_view(scene, cam, m.R_world_body, m.p_world, view);
    encode_grey(view, 0, 0, grey);
    const cv::Mat image(cam.height, cam.width, CV_8UC1, grey.data());
    std::vector<cv::KeyPoint> keypoints;
    orb->detect(image, keypoints);
    EXPECT_GE(keypoints.size(), 900u) << "t=" << t;
    // Spread: most cells of a 4x4 grid hold features.
    bool cell[16] = {};
    for (const auto& k : keypoints)
      cell[static_cast<int>(k.pt.y / 120) * 4 + static_cast<int>(k.pt.x / 160)] = true;
    int occupied = 0;
    for (bool c : cell) occupied += c;
    EXPECT_GE(occupied, 13) << "t=" << t;
  }
}

TEST(GenerateRender, KinectDepthNoiseFollowsTheModel) {
  const Scene scene = Scene::room(1);
  const auto traj = make_trajectory("sweep", 10.0);
  const PinholeCamera cam = camera(320, 240);
  RenderedView view;
  const MotionState m = traj->at(5.0);
  render_view(scene, cam, m.R_world_body, m.p_world, view);
  DepthSensorModel exact, kinect;
  exact.focal_px = kinect.focal_px = cam.fx;
  kinect.kinect_noise = true;
  std::vector<uint16_t> clean, noisy, noisy_again, other_frame;
  encode_depth(view, exact, 7, clean);
  encode_depth(view, kinect, 7, noisy);
  encode_depth(view, kinect, 7, noisy_again);
  encode_depth(view, kinect, 8, other_frame);
  EXPECT_EQ(noisy, noisy_again);
  EXPECT_NE(noisy, other_frame);
  // Normalised error (z_noisy - z) / sigma(z) over valid pixels: mean ~0, std ~1 (plus the
  // disparity quantisation, which adds up to step/sqrt(12) in disparity).
  double sum = 0, sum_sq = 0;
  int valid = 0, dropped = 0;
  for (size_t i = 0; i < clean.size(); ++i) {
    if (clean[i] == 0) continue;
    if (noisy[i] == 0) {
      ++dropped;
      continue;
    }
    const double z = clean[i] / 5000.0, zn = noisy[i] / 5000.0;
    const double quant = z * z / (kinect.ir_baseline_m * cam.fx) * kinect.disparity_step_px / std::sqrt(12.0);
    const double e = (zn - z) / std::sqrt(kinect_depth_sigma(z) * kinect_depth_sigma(z) + quant * quant);
    sum += e;
    sum_sq += e * e;
    ++valid;
  }
  const double mean = sum / valid, stddev = std::sqrt(sum_sq / valid - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.05);
  EXPECT_NEAR(stddev, 1.0, 0.15);
  const double dropped_fraction = dropped / static_cast<double>(valid + dropped);
  EXPECT_GT(dropped_fraction, 0.001);  // edges exist in the view
  EXPECT_LT(dropped_fraction, 0.10);
}

// The renderer culls objects per image tile; it must see exactly what testing every object
// along every ray sees.
TEST(GenerateRender, TileCullingMatchesFullRayCasting) {
  const Scene scene = Scene::room(1);
  const PinholeCamera cam = camera(160, 120);
  RenderedView view;
  for (const auto& name : trajectory_names()) {
    const auto traj = make_trajectory(name, 10.0);
    for (int k = 0; k <= 40; ++k) {
      const MotionState m = traj->at(10.0 * k / 40);
      render_view(scene, cam, m.R_world_body, m.p_world, view);
      for (int v = 0; v < cam.height; ++v)
        for (int u = 0; u < cam.width; ++u) {
          SurfaceHit hit;
          ASSERT_TRUE(scene.intersect(m.p_world, m.R_world_body * back_project(cam, u, v, 1.0), hit));
          ASSERT_EQ(view.depth[static_cast<size_t>(v * cam.width + u)], static_cast<float>(hit.t))
              << name << " k=" << k << " u=" << u << " v=" << v;
        }
    }
  }
}
