// The generator's indoor scene: analytic primitives, exact ray intersection, the exact
// distance to the nearest surface (for tests of anything that reconstructs the scene) and
// surface sampling for the ground-truth point cloud.
//
// World frame: z up, floor at z = 0. The room is the inside of [0,5] x [0,4] x [0,3] m.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "runner/generate/texture.h"

namespace slamperf::generate {

struct SurfaceHit {
  double t = 0;                 // ray parameter: hit = origin + t * direction
  Eigen::Vector3d normal;       // unit, world frame, facing the ray's side
  int material = 0;
  float u = 0, v = 0;           // surface coordinates in metres (texture lookup)
};

// A box rotated by `yaw` about the world z axis.
struct SceneBox {
  Eigen::Vector3d centre;
  Eigen::Vector3d half_size;
  double yaw = 0;
  int material = 0;
  double cos_yaw = 1, sin_yaw = 0;  // cached: intersection runs per pixel
};
struct SceneSphere {
  Eigen::Vector3d centre;
  double radius = 0;
  int material = 0;
};
// Vertical capped cylinder standing on `base` (centre of its bottom disc).
struct SceneCylinder {
  Eigen::Vector3d base;
  double radius = 0, height = 0;
  int material = 0;
};

class Scene {
 public:
  // The default room with its objects; `seed` changes the textures only.
  static Scene room(uint64_t seed);

  // Nearest intersection with t > 0 along origin + t * direction (direction need not be
  // unit). Rays from inside the room always hit something.
  bool intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                 SurfaceHit& hit) const;
  // Same, testing the room and only the listed objects (the renderer culls per image tile).
  bool intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                 std::span<const uint16_t> objects, SurfaceHit& hit) const;
  // Objects are numbered 0..object_count()-1; bounds are a world-axis-aligned box around one.
  int object_count() const;
  void object_bounds(int object, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;

  // Exact (unsigned) distance from p to the nearest surface of the scene.
  double distance_to_surface(const Eigen::Vector3d& p) const;
  // True if p is inside an object or outside the room.
  bool inside_solid(const Eigen::Vector3d& p) const;

  // Points on the visible surfaces (not under or inside another object), on a regular grid
  // per face with the spacing that gives about `approx_count` points.
  std::vector<Eigen::Vector3f> sample_surface(int approx_count) const;

  Rgb albedo(const SurfaceHit& hit) const { return textures_.albedo(hit.material, hit.u, hit.v); }
  const Eigen::Vector3d& light_position() const { return light_; }
  const Eigen::Vector3d& room_min() const { return room_min_; }
  const Eigen::Vector3d& room_max() const { return room_max_; }
  const std::vector<SceneBox>& boxes() const { return boxes_; }

 private:
  Scene(uint64_t seed, std::vector<MaterialKind> materials);
  bool intersect_room(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& best, SurfaceHit& hit) const;
  void intersect_object(int object, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& best,
                        SurfaceHit& hit) const;

  Eigen::Vector3d room_min_, room_max_;
  std::vector<SceneBox> boxes_;
  std::vector<SceneSphere> spheres_;
  std::vector<SceneCylinder> cylinders_;
  Eigen::Vector3d light_;
  TextureSet textures_;
};

}  // namespace slamperf::generate
