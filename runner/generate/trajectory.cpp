#include "runner/generate/trajectory.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <numbers>

#include "runner/common/error.h"
#include "runner/generate/jet.h"

namespace slamperf::generate {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// Position (x, y, z) and yaw, pitch, roll of the "vehicle" frame (x forward, y left, z up)
// as functions of the eased path parameter s.
struct PathPoint {
  Jet x, y, z;
  Jet yaw, pitch, roll;  // R_world_vehicle = Rz(yaw) Ry(pitch) Rx(roll); pitch > 0 looks down
};
using PathFn = PathPoint (*)(Jet s);

PathPoint sweep_path(Jet s) {
  PathPoint p;
  p.x = 2.0 + 1.4 * s;
  p.y = 1.6 + 1.0 * s + 0.25 * sin(2 * kPi * s);
  p.z = 1.4 + 0.15 * s + 0.05 * sin(3 * kPi * s);
  p.yaw = 200 * kDeg - 170 * kDeg * s;
  p.pitch = 20 * kDeg + 5 * kDeg * sin(2 * kPi * s);
  p.roll = 3 * kDeg * sin(kPi * s);
  return p;
}

PathPoint orbit_path(Jet s) {
  const Jet angle = kPi + 2 * kPi * s;  // starts at (cx - r, cy), looking +x at the centre
  constexpr double kRadius = 1.2, kCentreX = 2.5, kCentreY = 2.0;
  PathPoint p;
  p.x = kCentreX + kRadius * cos(angle);
  p.y = kCentreY + kRadius * sin(angle);
  p.z = 1.45 + 0.05 * sin(2 * angle);
  p.yaw = angle + kPi;
  p.pitch = Jet::constant(30 * kDeg);
  p.roll = Jet::constant(0);
  return p;
}

// Camera axes in the vehicle frame: x right = -y_v, y down = -z_v, z forward = +x_v.
Eigen::Matrix3d vehicle_from_camera() {
  Eigen::Matrix3d R;
  R << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return R;
}

class PathTrajectory final : public Trajectory {
 public:
  PathTrajectory(PathFn path, double duration) : path_(path), duration_(duration) {}

  double duration() const override { return duration_; }

  MotionState at(double t) const override {
    t = std::clamp(t, 0.0, duration_);
    // Ease: s = (1 - cos(pi u)) / 2 with u = t / T; derivatives w.r.t. t.
    const Jet u = Jet::variable(t) * (1.0 / duration_);
    const Jet s = 0.5 * (1.0 - cos(kPi * u));
    const PathPoint p = path_(s);

    MotionState m;
    m.p_world = {p.x.v, p.y.v, p.z.v};
    m.v_world = {p.x.d, p.y.d, p.z.d};
    m.a_world = {p.x.dd, p.y.dd, p.z.dd};

    const double psi = p.yaw.v, theta = p.pitch.v, phi = p.roll.v;
    const Eigen::Matrix3d R_world_vehicle =
        (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    static const Eigen::Matrix3d R_vehicle_camera = vehicle_from_camera();
    m.R_world_body = R_world_vehicle * R_vehicle_camera;

    // Body rates of a ZYX (yaw-pitch-roll) rotation, in the vehicle frame.
    const double dpsi = p.yaw.d, dtheta = p.pitch.d, dphi = p.roll.d;
    const Eigen::Vector3d omega_vehicle{
        dphi - dpsi * std::sin(theta),
        dtheta * std::cos(phi) + dpsi * std::sin(phi) * std::cos(theta),
        -dtheta * std::sin(phi) + dpsi * std::cos(phi) * std::cos(theta)};
    m.omega_body = R_vehicle_camera.transpose() * omega_vehicle;
    return m;
  }

 private:
  PathFn path_;
  double duration_;
};

struct NamedPath {
  const char* name;
  PathFn path;
};
constexpr std::array<NamedPath, 2> kPaths{{{"sweep", sweep_path}, {"orbit", orbit_path}}};

}  // namespace

std::vector<std::string> trajectory_names() {
  std::vector<std::string> names;
  for (const auto& p : kPaths) names.emplace_back(p.name);
  return names;
}

std::unique_ptr<Trajectory> make_trajectory(const std::string& name, double duration_s) {
  SLAMPERF_CHECK(duration_s > 0);
  for (const auto& p : kPaths)
    if (name == p.name) return std::make_unique<PathTrajectory>(p.path, duration_s);
  std::string valid;
  for (const auto& p : kPaths) valid += std::string(valid.empty() ? "" : ", ") + p.name;
  throw UsageError("--trajectory: unknown trajectory '" + name + "' (valid: " + valid + ")");
}

}  // namespace slamperf::generate
