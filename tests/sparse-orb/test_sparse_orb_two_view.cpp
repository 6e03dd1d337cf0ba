// Monocular geometry on exact synthetic scenes: linear triangulation and its checks, the
// two-view initialiser's model choice (a plane picks the homography, a 3-D scene the
// fundamental matrix) and recovered motion, and the local bundle adjustment.
#include <gtest/gtest.h>

#include "pose_optimizer.h"
#include "triangulation.h"
#include "two_view_initialiser.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace slamperf::sparse_orb;

namespace {

const Camera kCamera(640, 480, 500, 500, 320, 240, 0);

Eigen::Isometry3d motion() {
  // The current camera relative to the reference one: a sideways step with a turn.
  Eigen::Isometry3d T_cur_ref = Eigen::Isometry3d::Identity();
  T_cur_ref.linear() = (Eigen::AngleAxisd(0.08, Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX())).toRotationMatrix();
  T_cur_ref.translation() = Eigen::Vector3d(-0.3, 0.04, 0.05);
  return T_cur_ref;
}

struct Scene {
  std::vector<Eigen::Vector3d> points;  // reference camera
  std::vector<Eigen::Vector2d> ref, cur;
  std::vector<double> sigma2;
};

// Points seen in both images: on the plane z = 3 + 0.3 x (planar) or at depths 2..6 m.
Scene make_scene(bool planar, const Eigen::Isometry3d& T_cur_ref) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 640), v(0, 480), depth(2, 6);
  Scene s;
  while (s.points.size() < 300) {
    const double x = (u(rng) - kCamera.cx) / kCamera.fx, y = (v(rng) - kCamera.cy) / kCamera.fy;
    const double z = planar ? 3.0 / (1.0 - 0.3 * x) : depth(rng);
    const Eigen::Vector3d p(x * z, y * z, z);
    const Eigen::Vector3d q = T_cur_ref * p;
    if (q.z() <= 0) continue;
    const Eigen::Vector2d a = kCamera.project(p), b = kCamera.project(q);
    if (!kCamera.in_image(b.x(), b.y())) continue;
    s.points.push_back(p);
    s.ref.push_back(a);
    s.cur.push_back(b);
    s.sigma2.push_back(1.0);
  }
  return s;
}

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

double direction_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

void expect_motion_and_points(const Scene& s, const TwoViewResult& r, const Eigen::Isometry3d& truth) {
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_LT(rotation_angle(r.T_cur_ref.linear(), truth.linear()), 1e-3);
  EXPECT_LT(direction_angle(r.T_cur_ref.translation(), truth.translation()), 1e-3);
  // Scaled so that the median depth of the good points is 1: the truth times one factor.
  std::vector<double> depths;
  for (size_t k = 0; k < s.points.size(); ++k)
    if (r.good[k]) depths.push_back(r.points[k].z());
  ASSERT_GE(depths.size(), 250u);
  std::nth_element(depths.begin(), depths.begin() + static_cast<long>(depths.size() / 2), depths.end());
  EXPECT_NEAR(depths[depths.size() / 2], 1.0, 1e-9);
  const double scale = r.T_cur_ref.translation().norm() / truth.translation().norm();
  for (size_t k = 0; k < s.points.size(); ++k)
    if (r.good[k]) {
      EXPECT_LT((r.points[k] - scale * s.points[k]).norm(), 1e-4 * scale * s.points[k].norm()) << k;
    }
}

}  // namespace

TEST(Triangulation, RecoversExactPointsFromTwoAndThreeViews) {
  const Eigen::Isometry3d T1 = Eigen::Isometry3d::Identity(), T2 = motion();
  Eigen::Isometry3d T3 = motion();
  T3.translation() *= -1.5;
  for (const Eigen::Vector3d& X : {Eigen::Vector3d(0.3, -0.2, 3), Eigen::Vector3d(-1, 0.5, 5.5)}) {
    std::vector<TriangulationView> views;
    for (const auto& T : {T1, T2, T3}) views.push_back({T, kCamera.project(T * X), 1.0});
    Eigen::Vector3d P;
    ASSERT_TRUE(triangulate_linear(kCamera, std::span(views).first(2), P));
    EXPECT_LT((P - X).norm(), 1e-9);
    ASSERT_TRUE(triangulate_linear(kCamera, views, P));
    EXPECT_LT((P - X).norm(), 1e-9);
    double cos = 0;
    ASSERT_TRUE(triangulate_checked(kCamera, views[0], views[1], {}, P, &cos));
    EXPECT_LT((P - X).norm(), 1e-9);
    EXPECT_NEAR(cos, parallax_cos(T1, T2, X), 1e-12);
  }
}

TEST(Triangulation, ChecksRejectPointsBehindOffTheirRaysOrWithoutParallax) {
  const Eigen::Isometry3d T1 = Eigen::Isometry3d::Identity(), T2 = motion();
  const Eigen::Vector3d X(0.3, -0.2, 3);
  TriangulationView a{T1, kCamera.project(T1 * X), 1.0}, b{T2, kCamera.project(T2 * X), 1.0};
  Eigen::Vector3d P;
  // Rays that meet behind both cameras.
  TriangulationView a_behind = a, b_behind = b;
  const Eigen::Vector3d behind = -X;
  a_behind.pixel = kCamera.project(-(T1 * behind));
  b_behind.pixel = kCamera.project(-(T2 * behind));
  EXPECT_FALSE(triangulate_checked(kCamera, a_behind, b_behind, {}, P));
  // One position 8 px off across the epipolar lines: the two rays miss each other by about 4 px
  // in each image, far over chi-square 5.991 at sigma 1, within it at sigma 4.
  TriangulationView off = b;
  off.pixel.y() += 8;
  EXPECT_FALSE(triangulate_checked(kCamera, a, off, {}, P));
  off.sigma2 = 16;
  a.sigma2 = 16;
  EXPECT_TRUE(triangulate_checked(kCamera, a, off, {}, P));
  a.sigma2 = 1;
  // A point 200 m away: the rays are nearly parallel.
  const Eigen::Vector3d far(2, 1, 200);
  EXPECT_FALSE(triangulate_checked(kCamera, {T1, kCamera.project(T1 * far), 1}, {T2, kCamera.project(T2 * far), 1}, {}, P));
}

// Reconstructs the planar or 3-D scene and checks the model chosen (R_H against 0.45) and the motion.
void expect_model_and_motion(bool planar) {
  const Eigen::Isometry3d truth = motion();
  const Scene s = make_scene(planar, truth);
  const TwoViewResult r = reconstruct_two_view(kCamera, s.ref, s.cur, s.sigma2, {});
  EXPECT_EQ(r.homography, planar) << "R_H " << r.score_ratio;
  EXPECT_EQ(r.score_ratio > 0.45, planar) << "R_H " << r.score_ratio;
  expect_motion_and_points(s, r, truth);
}

TEST(TwoViewInitialiser, APlanarSceneChoosesTheHomographyAndRecoversTheMotion) { expect_model_and_motion(true); }

TEST(TwoViewInitialiser, AThreeDimensionalSceneChoosesTheFundamentalMatrixAndRecoversTheMotion) {
  expect_model_and_motion(false);
}

TEST(TwoViewInitialiser, APureRotationIsRefusedForWantOfParallax) {
  Eigen::Isometry3d truth = motion();
  truth.translation() = Eigen::Vector3d(1e-5, 0, 0);
  const Scene s = make_scene(false, truth);
  const TwoViewResult r = reconstruct_two_view(kCamera, s.ref, s.cur, s.sigma2, {});
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.reason.empty());
}
