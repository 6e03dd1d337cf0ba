#include "tests/kfusion/synthetic_scene.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace slamperf::test {

namespace {

struct Box {
  Eigen::Vector3d lo, hi;
};
struct Sphere {
  Eigen::Vector3d c;
  double r;
};

// Room frame: x right, y down (floor at +1.4), z forward; the first camera is near the origin.
const Box kRoom{{-2.2, -1.6, -1.2}, {2.2, 1.4, 3.3}};
const Box kObjects[] = {
    {{-1.3, 0.6, 1.8}, {-0.5, 1.4, 2.6}},   // crate on the floor, left
    {{0.6, 0.2, 2.4}, {1.4, 1.4, 3.0}},     // cabinet, right
    {{-0.3, -0.4, 3.0}, {0.5, 0.4, 3.3}},   // frame on the back wall
    {{1.6, -0.8, 0.8}, {2.2, 0.2, 1.6}},    // shelf on the right wall
};
const Sphere kSpheres[] = {{{0.1, 1.0, 1.9}, 0.4}, {{-1.6, -0.3, 2.8}, 0.35}};

double box_distance(const Eigen::Vector3d& p, const Box& b) {
  const Eigen::Vector3d q = (b.lo - p).cwiseMax(p - b.hi);
  if ((q.array() <= 0).all()) return -q.maxCoeff();
  return q.cwiseMax(0.0).norm();
}

// Nearest positive hit distance of the ray o + t d with the scene (t in units of |d|).
double raycast_scene(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  // Inside of the room: exit distance of the slab test.
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) continue;
    const double t = ((d[a] > 0 ? kRoom.hi[a] : kRoom.lo[a]) - o[a]) / d[a];
    if (t > 0) best = std::min(best, t);
  }
  for (const Box& b : kObjects) {
    double t0 = 0, t1 = std::numeric_limits<double>::infinity();
    bool miss = false;
    for (int a = 0; a < 3 && !miss; ++a) {
      if (d[a] == 0) {
        miss = o[a] < b.lo[a] || o[a] > b.hi[a];
        continue;
      }
      double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      miss = t0 > t1;
    }
    if (!miss && t0 > 0) best = std::min(best, t0);
  }
  for (const Sphere& s : kSpheres) {
    const Eigen::Vector3d oc = o - s.c;
    const double a = d.dot(d), b = oc.dot(d), c = oc.dot(oc) - s.r * s.r;
    const double disc = b * b - a * c;
    if (disc < 0) continue;
    const double t = (-b - std::sqrt(disc)) / a;
    if (t > 0) best = std::min(best, t);
  }
  return best;
}

Eigen::Matrix4d pose_at(double s) {
  // A loop-free sweep: sideways and forward with a slow pan and tilt (s in [0, 1]).
  const double pi = 3.14159265358979323846;
  const Eigen::Vector3d t(-0.6 + 1.2 * s, -0.1 + 0.15 * std::sin(pi * s), -0.3 + 0.6 * s);
  const double yaw = (-12 + 24 * s) * pi / 180, pitch = 6 * std::sin(2 * pi * s) * pi / 180;
  const double roll = 3 * std::sin(pi * s) * pi / 180;
  Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()))
                          .toRotationMatrix();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = t;
  return T;
}

}  // namespace

SyntheticSequence make_room_sequence(const SequenceOptions& options) {
  SyntheticSequence seq;
  seq.camera = options.camera;
  const SceneCamera& cam = options.camera;
  seq.T_room_world = pose_at(0);
  const Eigen::Matrix4d T_world_room = seq.T_room_world.inverse();
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int i = 0; i < options.frames; ++i) {
    const double s = options.frames > 1 ? options.sweep_fraction * i / (options.frames - 1) : 0.0;
    const Eigen::Matrix4d T_room_cam = pose_at(s);
    seq.poses.push_back(T_world_room * T_room_cam);
    seq.timestamps_ns.push_back(static_cast<int64_t>(i) * 33333333);
    std::vector<uint16_t> img(static_cast<size_t>(cam.width * cam.height));
    const Eigen::Matrix3d R = T_room_cam.topLeftCorner<3, 3>();
    const Eigen::Vector3d o = T_room_cam.topRightCorner<3, 1>();
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u) {
        const Eigen::Vector3d ray_cam((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
        double z = raycast_scene(o, R * ray_cam);  // z-depth, since ray_cam.z == 1
        if (!std::isfinite(z)) z = 0;
        if (options.kinect_noise && z > 0) {
          // Axial noise of a Kinect v1 (Nguyen et al. 2012): 1.2 mm + 1.9 mm (z - 0.4)^2.
          z += (0.0012 + 0.0019 * (z - 0.4) * (z - 0.4)) * gauss(rng);
        }
        const double raw = std::round(z * cam.depth_scale);
        img[static_cast<size_t>(v * cam.width + u)] =
            static_cast<uint16_t>(std::clamp(raw, 0.0, 65535.0));
      }
    seq.depth.push_back(std::move(img));
  }
  return seq;
}

double distance_to_scene(const SyntheticSequence& seq, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = (seq.T_room_world * p_world.homogeneous()).head<3>();
  double d = std::abs(box_distance(p, kRoom));
  for (const Box& b : kObjects) d = std::min(d, std::abs(box_distance(p, b)));
  for (const Sphere& s : kSpheres) d = std::min(d, std::abs((p - s.c).norm() - s.r));
  return d;
}

slamperf_sensor_info depth_sensor_info(const SceneCamera& camera) {
  slamperf_sensor_info s{};
  s.struct_size = sizeof(s);
  s.id = 1;
  s.type = SLAMPERF_SENSOR_DEPTH;
  s.name = "depth";
  s.rate_hz = 30;
  for (int i = 0; i < 16; ++i) s.T_body_sensor[i] = (i % 5 == 0) ? 1 : 0;
  s.camera.width = static_cast<uint32_t>(camera.width);
  s.camera.height = static_cast<uint32_t>(camera.height);
  s.camera.pixel_format = SLAMPERF_PIXEL_DEPTH_U16;
  s.camera.distortion_model = SLAMPERF_DISTORTION_NONE;
  s.camera.fx = camera.fx;
  s.camera.fy = camera.fy;
  s.camera.cx = camera.cx;
  s.camera.cy = camera.cy;
  s.camera.depth_scale = camera.depth_scale;
  return s;
}

slamperf_frame depth_frame(const SyntheticSequence& seq, size_t index) {
  slamperf_frame f{};
  f.struct_size = sizeof(f);
  f.sensor_id = 1;
  f.timestamp_ns = seq.timestamps_ns[index];
  f.data = seq.depth[index].data();
  f.width = static_cast<uint32_t>(seq.camera.width);
  f.height = static_cast<uint32_t>(seq.camera.height);
  f.stride_bytes = f.width * 2;
  f.size_bytes = static_cast<uint64_t>(f.stride_bytes) * f.height;
  f.pixel_format = SLAMPERF_PIXEL_DEPTH_U16;
  return f;
}

}  // namespace slamperf::test
