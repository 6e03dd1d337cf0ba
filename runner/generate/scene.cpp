#include "runner/generate/scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "runner/common/error.h"

namespace slamperf::generate {
namespace {

using Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinT = 1e-9;
constexpr double kDeg = std::numbers::pi / 180.0;

// Signed distance to an axis-aligned box centred at the origin (negative inside).
double box_sdf(const Vector3d& local, const Vector3d& half) {
  const Vector3d q = local.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

struct BoxFrame {
  double c, s;  // cos/sin of yaw
  Vector3d to_local(const Vector3d& v) const { return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z()}; }
  Vector3d to_world(const Vector3d& v) const { return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()}; }
};
BoxFrame frame_of(const SceneBox& b) { return {b.cos_yaw, b.sin_yaw}; }

// Slab test in the box's frame: entry parameter and the entry face's axis and sign.
bool slab_entry(const Vector3d& o, const Vector3d& d, const Vector3d& half, double& t_near,
                int& axis, double& sign) {
  t_near = -kInf;
  double t_far = kInf;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (std::fabs(o[i]) > half[i]) return false;
      continue;
    }
    const double inv = 1.0 / d[i];
    double t0 = (-half[i] - o[i]) * inv, t1 = (half[i] - o[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_near) {
      t_near = t0;
      axis = i;
      sign = d[i] < 0 ? 1.0 : -1.0;
    }
    t_far = std::min(t_far, t1);
  }
  return t_near <= t_far && t_near > kMinT;
}

struct Rect {
  Vector3d origin, edge_u, edge_v, normal;
};

void sample_rect(const Rect& r, double spacing, std::vector<Vector3d>& points,
                 std::vector<Vector3d>& normals) {
  const int nu = std::max(1, static_cast<int>(std::lround(r.edge_u.norm() / spacing)));
  const int nv = std::max(1, static_cast<int>(std::lround(r.edge_v.norm() / spacing)));
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      points.push_back(r.origin + (i + 0.5) / nu * r.edge_u + (j + 0.5) / nv * r.edge_v);
      normals.push_back(r.normal);
    }
}

// The six faces of a (possibly rotated) box, outward normals.
std::vector<Rect> box_faces(const Vector3d& centre, const Vector3d& half, const BoxFrame& f) {
  std::vector<Rect> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      Vector3d n = Vector3d::Zero(), e1 = Vector3d::Zero(), e2 = Vector3d::Zero();
      n[axis] = sign;
      e1[a1] = 2 * half[a1];
      e2[a2] = 2 * half[a2];
      const Vector3d local_origin = sign * half[axis] * Vector3d::Unit(axis) - 0.5 * e1 - 0.5 * e2;
      faces.push_back({centre + f.to_world(local_origin), f.to_world(e1), f.to_world(e2), f.to_world(n)});
    }
  return faces;
}

}  // namespace

Scene::Scene(uint64_t seed, std::vector<MaterialKind> materials)
    : textures_(seed, materials) {}

Scene Scene::room(uint64_t seed) {
  // Materials: 0 floor, 1 ceiling, 2..5 walls (x=0, x=5, y=0, y=4), then one per object.
  constexpr int kObjects = 13;
  std::vector<MaterialKind> materials{MaterialKind::Floor, MaterialKind::Ceiling,
                                      MaterialKind::Wall,  MaterialKind::Wall,
                                      MaterialKind::Wall,  MaterialKind::Wall};
  materials.insert(materials.end(), kObjects, MaterialKind::Object);
  Scene s(seed, materials);
  s.room_min_ = {0, 0, 0};
  s.room_max_ = {5, 4, 3};
  s.light_ = {2.5, 2.0, 2.8};
  int m = 6;
  auto box = [&](Vector3d centre, Vector3d half, double yaw_deg) {
    s.boxes_.push_back({centre, half, yaw_deg * kDeg, m++, std::cos(yaw_deg * kDeg), std::sin(yaw_deg * kDeg)});
  };
  box({4.2, 2.8, 0.375}, {0.4, 0.6, 0.375}, 0);     // table by the x=5 wall
  box({4.3, 3.0, 0.875}, {0.15, 0.2, 0.125}, 20);   // box on the table
  box({0.3, 3.2, 0.9}, {0.25, 0.5, 0.9}, 0);        // tall cabinet by the x=0 wall
  box({0.9, 0.8, 0.25}, {0.25, 0.25, 0.25}, 30);    // cube on the floor
  box({2.5, 2.0, 0.2}, {0.3, 0.3, 0.2}, 15);        // low box in the centre (orbit target)
  box({2.5, 0.15, 1.55}, {0.6, 0.15, 0.15}, 0);     // shelf on the y=0 wall
  box({4.5, 1.2, 0.3}, {0.3, 0.3, 0.3}, -10);       // crate
  box({0.05, 1.2, 1.4}, {0.05, 0.4, 0.3}, 0);       // panel on the x=0 wall
  box({3.0, 3.95, 1.8}, {0.5, 0.05, 0.35}, 0);      // panel on the y=4 wall
  box({2.4, 3.75, 0.45}, {0.3, 0.25, 0.45}, 0);     // chest of drawers by the y=4 wall
  s.spheres_.push_back({{3.0, 0.6, 0.4}, 0.4, m++});
  s.cylinders_.push_back({{1.5, 3.6, 0.0}, 0.15, 1.1, m++});   // post by the y=4 wall
  s.cylinders_.push_back({{3.55, 3.6, 0.0}, 0.2, 1.1, m++});   // pedestal by the y=4 wall
  SLAMPERF_CHECK(m == 6 + kObjects);  // one material per object
  return s;
}

bool Scene::intersect_room(const Vector3d& o, const Vector3d& d, double& best, SurfaceHit& hit) const {
  // From inside: the exit face of the slab.
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    double t = kInf;
    if (d[i] > 0) t = (room_max_[i] - o[i]) / d[i];
    else if (d[i] < 0) t = (room_min_[i] - o[i]) / d[i];
    if (t < best) {
      best = t;
      axis = i;
    }
  }
  if (axis < 0) return false;
  const bool positive = d[axis] > 0;
  hit.normal = Vector3d::Zero();
  hit.normal[axis] = positive ? -1.0 : 1.0;
  static constexpr int kMaterialOfFace[3][2] = {{2, 3}, {4, 5}, {0, 1}};
  hit.material = kMaterialOfFace[axis][positive ? 1 : 0];
  const Vector3d p = o + best * d;
  if (axis == 2) hit.u = static_cast<float>(p.x()), hit.v = static_cast<float>(p.y());
  else if (axis == 0) hit.u = static_cast<float>(p.y()), hit.v = static_cast<float>(p.z());
  else hit.u = static_cast<float>(p.x()), hit.v = static_cast<float>(p.z());
  return true;
}

void Scene::intersect_object(int object, const Vector3d& o, const Vector3d& d, double& best,
                             SurfaceHit& hit) const {
  const auto n_boxes = static_cast<int>(boxes_.size()), n_spheres = static_cast<int>(spheres_.size());
  if (object < n_boxes) {
    const SceneBox& b = boxes_[static_cast<size_t>(object)];
    const BoxFrame f = frame_of(b);
    const Vector3d lo = f.to_local(o - b.centre), ld = f.to_local(d);
    double t;
    int axis = 0;
    double sign = 1;
    if (!slab_entry(lo, ld, b.half_size, t, axis, sign) || t >= best) return;
    best = t;
    Vector3d n = Vector3d::Zero();
    n[axis] = sign;
    hit.normal = f.to_world(n);
    hit.material = b.material;
    const Vector3d lp = lo + t * ld + b.half_size;
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    const double face_offset = 3.0 * (2 * axis + (sign > 0 ? 1 : 0));
    hit.u = static_cast<float>(lp[a1] + face_offset);
    hit.v = static_cast<float>(lp[a2]);
    return;
  }
  if (object < n_boxes + n_spheres) {
    const SceneSphere& s = spheres_[static_cast<size_t>(object - n_boxes)];
    const Vector3d oc = o - s.centre;
    const double a = d.squaredNorm(), half_b = oc.dot(d), c = oc.squaredNorm() - s.radius * s.radius;
    const double disc = half_b * half_b - a * c;
    if (disc < 0) return;
    const double t = (-half_b - std::sqrt(disc)) / a;
    if (t <= kMinT || t >= best) return;
    best = t;
    const Vector3d q = (oc + t * d) / s.radius;
    hit.normal = q;
    hit.material = s.material;
    hit.u = static_cast<float>(s.radius * std::atan2(q.y(), q.x()));
    hit.v = static_cast<float>(s.radius * std::acos(std::clamp(q.z(), -1.0, 1.0)));
    return;
  }
  const SceneCylinder& c = cylinders_[static_cast<size_t>(object - n_boxes - n_spheres)];
  const double ox = o.x() - c.base.x(), oy = o.y() - c.base.y();
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 0) {
    const double half_b = ox * d.x() + oy * d.y(), cc = ox * ox + oy * oy - c.radius * c.radius;
    const double disc = half_b * half_b - a * cc;
    if (disc >= 0) {
      const double t = (-half_b - std::sqrt(disc)) / a;
      const double z = o.z() + t * d.z() - c.base.z();
      if (t > kMinT && t < best && z >= 0 && z <= c.height) {
        best = t;
        const double nx = (ox + t * d.x()) / c.radius, ny = (oy + t * d.y()) / c.radius;
        hit.normal = {nx, ny, 0};
        hit.material = c.material;
        hit.u = static_cast<float>(c.radius * std::atan2(ny, nx));
        hit.v = static_cast<float>(z);
      }
    }
  }
  if (d.z() == 0) return;
  for (double cap_z : {c.base.z(), c.base.z() + c.height}) {
    const double t = (cap_z - o.z()) / d.z();
    if (t <= kMinT || t >= best) continue;
    const double hx = ox + t * d.x(), hy = oy + t * d.y();
    if (hx * hx + hy * hy > c.radius * c.radius) continue;
    best = t;
    hit.normal = {0, 0, o.z() > cap_z ? 1.0 : -1.0};
    hit.material = c.material;
    hit.u = static_cast<float>(hx + 10.0);
    hit.v = static_cast<float>(hy);
  }
}

bool Scene::intersect(const Vector3d& o, const Vector3d& d, SurfaceHit& hit) const {
  double best = kInf;
  intersect_room(o, d, best, hit);
  for (int i = 0; i < object_count(); ++i) intersect_object(i, o, d, best, hit);
  if (best == kInf) return false;
  hit.t = best;
  return true;
}

bool Scene::intersect(const Vector3d& o, const Vector3d& d, std::span<const uint16_t> objects,
                      SurfaceHit& hit) const {
  double best = kInf;
  intersect_room(o, d, best, hit);
  for (uint16_t i : objects) intersect_object(i, o, d, best, hit);
  if (best == kInf) return false;
  hit.t = best;
  return true;
}

int Scene::object_count() const {
  return static_cast<int>(boxes_.size() + spheres_.size() + cylinders_.size());
}

void Scene::object_bounds(int object, Vector3d& lo, Vector3d& hi) const {
  const auto n_boxes = static_cast<int>(boxes_.size()), n_spheres = static_cast<int>(spheres_.size());
  if (object < n_boxes) {
    const SceneBox& b = boxes_[static_cast<size_t>(object)];
    // Extent of a box rotated about z.
    const double ex = std::fabs(b.cos_yaw) * b.half_size.x() + std::fabs(b.sin_yaw) * b.half_size.y();
    const double ey = std::fabs(b.sin_yaw) * b.half_size.x() + std::fabs(b.cos_yaw) * b.half_size.y();
    const Vector3d e{ex, ey, b.half_size.z()};
    lo = b.centre - e;
    hi = b.centre + e;
  } else if (object < n_boxes + n_spheres) {
    const SceneSphere& s = spheres_[static_cast<size_t>(object - n_boxes)];
    lo = s.centre - Vector3d::Constant(s.radius);
    hi = s.centre + Vector3d::Constant(s.radius);
  } else {
    const SceneCylinder& c = cylinders_[static_cast<size_t>(object - n_boxes - n_spheres)];
    lo = c.base - Vector3d(c.radius, c.radius, 0);
    hi = c.base + Vector3d(c.radius, c.radius, c.height);
  }
}

double Scene::distance_to_surface(const Vector3d& p) const {
  const Vector3d room_centre = 0.5 * (room_min_ + room_max_), room_half = 0.5 * (room_max_ - room_min_);
  double d = std::fabs(box_sdf(p - room_centre, room_half));
  for (const auto& b : boxes_)
    d = std::min(d, std::fabs(box_sdf(frame_of(b).to_local(p - b.centre), b.half_size)));
  for (const auto& s : spheres_) d = std::min(d, std::fabs((p - s.centre).norm() - s.radius));
  for (const auto& c : cylinders_) {
    const double radial = std::hypot(p.x() - c.base.x(), p.y() - c.base.y()) - c.radius;
    const double axial = std::fabs(p.z() - c.base.z() - 0.5 * c.height) - 0.5 * c.height;
    const double sdf = std::min(std::max(radial, axial), 0.0) +
                       std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
    d = std::min(d, std::fabs(sdf));
  }
  return d;
}

bool Scene::inside_solid(const Vector3d& p) const {
  for (int i = 0; i < 3; ++i)
    if (p[i] < room_min_[i] || p[i] > room_max_[i]) return true;
  for (const auto& b : boxes_) {
    const Vector3d l = frame_of(b).to_local(p - b.centre);
    if ((l.cwiseAbs() - b.half_size).maxCoeff() < 0) return true;
  }
  for (const auto& s : spheres_)
    if ((p - s.centre).norm() < s.radius) return true;
  for (const auto& c : cylinders_) {
    const double z = p.z() - c.base.z();
    if (z > 0 && z < c.height && std::hypot(p.x() - c.base.x(), p.y() - c.base.y()) < c.radius)
      return true;
  }
  return false;
}

std::vector<Eigen::Vector3f> Scene::sample_surface(int approx_count) const {
  std::vector<Rect> rects;
  // Room faces, normals pointing into the room.
  const Vector3d ext = room_max_ - room_min_;
  for (const Rect& r : box_faces(0.5 * (room_min_ + room_max_), 0.5 * ext, {1, 0}))
    rects.push_back({r.origin, r.edge_u, r.edge_v, -r.normal});
  for (const auto& b : boxes_)
    for (const Rect& r : box_faces(b.centre, b.half_size, frame_of(b))) rects.push_back(r);

  double area = 0;
  for (const auto& r : rects) area += r.edge_u.norm() * r.edge_v.norm();
  for (const auto& s : spheres_) area += 4 * std::numbers::pi * s.radius * s.radius;
  for (const auto& c : cylinders_)
    area += 2 * std::numbers::pi * c.radius * c.height + 2 * std::numbers::pi * c.radius * c.radius;
  const double spacing = std::sqrt(area / std::max(1, approx_count));

  std::vector<Vector3d> points, normals;
  for (const auto& r : rects) sample_rect(r, spacing, points, normals);
  for (const auto& s : spheres_) {
    // Fibonacci lattice: near-uniform points on the sphere.
    const int n = std::max(1, static_cast<int>(std::lround(4 * std::numbers::pi * s.radius * s.radius /
                                                           (spacing * spacing))));
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
      const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z), phi = golden * i;
      const Vector3d dir{r * std::cos(phi), r * std::sin(phi), z};
      points.push_back(s.centre + s.radius * dir);
      normals.push_back(dir);
    }
  }
  for (const auto& c : cylinders_) {
    const double circumference = 2 * std::numbers::pi * c.radius;
    const int na = std::max(3, static_cast<int>(std::lround(circumference / spacing)));
    const int nz = std::max(1, static_cast<int>(std::lround(c.height / spacing)));
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nz; ++j) {
        const double a = 2 * std::numbers::pi * (i + 0.5) / na;
        const Vector3d n{std::cos(a), std::sin(a), 0};
        points.push_back(c.base + c.radius * n + Vector3d(0, 0, (j + 0.5) / nz * c.height));
        normals.push_back(n);
      }
    const int ng = std::max(1, static_cast<int>(std::ceil(2 * c.radius / spacing)));
    for (double cap_z : {0.0, c.height})
      for (int i = 0; i < ng; ++i)
        for (int j = 0; j < ng; ++j) {
          const double x = -c.radius + (i + 0.5) * 2 * c.radius / ng;
          const double y = -c.radius + (j + 0.5) * 2 * c.radius / ng;
          if (x * x + y * y > c.radius * c.radius) continue;
          points.push_back(c.base + Vector3d(x, y, cap_z));
          normals.push_back({0, 0, cap_z > 0 ? 1.0 : -1.0});
        }
  }

  // Keep points whose outside neighbourhood is free space (drops the floor under boxes,
  // the bottoms of objects resting on something, faces touching a wall).
  std::vector<Eigen::Vector3f> cloud;
  cloud.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    if (!inside_solid(points[i] + 1e-3 * normals[i])) cloud.push_back(points[i].cast<float>());
  return cloud;
}

}  // namespace slamperf::generate
