// The scene's analytic geometry: intersections, distances, surface samples, clearance.
#include <gtest/gtest.h>

#include <random>

#include "runner/generate/scene.h"
#include "runner/generate/trajectory.h"

using namespace slamperf::generate;
using Eigen::Vector3d;

namespace {

Vector3d random_free_point(const Scene& scene, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> ux(0.05, 4.95), uy(0.05, 3.95), uz(0.05, 2.95);
  for (;;) {
    const Vector3d p{ux(rng), uy(rng), uz(rng)};
    if (!scene.inside_solid(p) && scene.distance_to_surface(p) > 0.01) return p;
  }
}

bool has_free_neighbourhood(const Scene& scene, const Eigen::Vector3f& pf) {
  const Vector3d p = pf.cast<double>();
  for (int k = 0; k < 8; ++k) {
    const Vector3d dir{k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0};
    if (!scene.inside_solid(p + 2e-3 / std::sqrt(3.0) * dir)) return true;
  }
  return false;
}

}  // namespace

TEST(GenerateScene, RayHitsLieOnTheNearestSurfaceAlongTheRay) {
  const Scene scene = Scene::room(1);
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n01;
  for (int i = 0; i < 20000; ++i) {
    const Vector3d o = random_free_point(scene, rng);
    const Vector3d d = Vector3d(n01(rng), n01(rng), n01(rng)) * 1.7;  // not unit on purpose
    SurfaceHit hit;
    ASSERT_TRUE(scene.intersect(o, d, hit)) << "a ray from inside the room must hit something";
    const Vector3d p = o + hit.t * d;
    EXPECT_LT(scene.distance_to_surface(p), 1e-9);
    EXPECT_NEAR(hit.normal.norm(), 1.0, 1e-12);
    EXPECT_LT(hit.normal.dot(d), 0.0) << "normal faces the ray";
    // No surface is closer along the ray than the hit: march and check clearance.
    const double hit_distance = hit.t * d.norm();
    EXPECT_GE(hit_distance + 1e-9, scene.distance_to_surface(o));
    for (double f : {0.25, 0.5, 0.75, 0.95})
      EXPECT_FALSE(scene.inside_solid(o + f * hit.t * d)) << "ray passed through a solid before its hit";
  }
}

TEST(GenerateScene, GroundTruthCloudLiesOnVisibleSurfaces) {
  const Scene scene = Scene::room(1);
  const auto cloud = scene.sample_surface(50000);
  EXPECT_GT(cloud.size(), 40000u);
  EXPECT_LT(cloud.size(), 52000u);
  size_t on_sphere = 0, on_ceiling = 0;
  for (const auto& p : cloud) {
    ASSERT_LT(scene.distance_to_surface(p.cast<double>()), 1e-5) << p.transpose();
    ASSERT_TRUE(has_free_neighbourhood(scene, p)) << "hidden point " << p.transpose();
    if (std::fabs((p.cast<double>() - Vector3d(3.0, 0.6, 0.4)).norm() - 0.4) < 1e-5) ++on_sphere;
    if (std::fabs(p.z() - 3.0f) < 1e-5f) ++on_ceiling;
  }
  EXPECT_GT(on_sphere, 500u);   // ~2 m^2 of 100 m^2
  EXPECT_GT(on_ceiling, 8000u);  // 20 m^2
}

TEST(GenerateScene, CloudExcludesFloorUnderObjects) {
  const Scene scene = Scene::room(1);
  for (const auto& p : scene.sample_surface(100000)) {
    // The low central box covers the floor around (2.5, 2.0): no floor points there.
    if (std::fabs(p.z()) < 1e-6f) {
      ASSERT_FALSE(std::hypot(p.x() - 2.5f, p.y() - 2.0f) < 0.25f) << p.transpose();
    }
  }
}

TEST(GenerateScene, TrajectoriesKeepHalfAMetreFromEverySurface) {
  const Scene scene = Scene::room(1);
  for (const auto& name : trajectory_names()) {
    const auto trajectory = make_trajectory(name, 10.0);
    double closest = 1e9;
    for (int i = 0; i <= 2000; ++i)
      closest = std::min(closest, scene.distance_to_surface(trajectory->at(10.0 * i / 2000).p_world));
    EXPECT_GE(closest, 0.5) << name;
  }
}

TEST(GenerateScene, SeedChangesTexturesNotGeometry) {
  const Scene a = Scene::room(1), b = Scene::room(2);
  SurfaceHit ha, hb;
  int different = 0;
  for (int i = 0; i < 100; ++i) {
    const Vector3d o{2.5, 2.0, 1.5}, d{std::cos(i * 0.1), std::sin(i * 0.1), -0.3};
    ASSERT_TRUE(a.intersect(o, d, ha));
    ASSERT_TRUE(b.intersect(o, d, hb));
    EXPECT_EQ(ha.t, hb.t);
    const Rgb ca = a.albedo(ha), cb = b.albedo(hb);
    if (ca.r != cb.r || ca.g != cb.g || ca.b != cb.b) ++different;
  }
  EXPECT_GT(different, 80);
}
