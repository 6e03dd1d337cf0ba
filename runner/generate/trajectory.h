// Smooth camera trajectories through the generator's room, with analytic derivatives.
//
// A trajectory is a path over normalised time s in [0, 1] (position and yaw/pitch/roll), run
// with a C-infinity ease-in/ease-out s(t) = (1 - cos(pi t / T)) / 2, so the camera starts and
// ends at rest and every derivative is continuous. Velocity, acceleration and body angular
// velocity are exact (forward-mode differentiation, jet.h), which is what the IMU needs.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace slamperf::generate {

// Kinematic state of the body (= the rgb/depth camera: x right, y down, z forward).
struct MotionState {
  Eigen::Matrix3d R_world_body = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();      // body origin in the world
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();      // d/dt p_world
  Eigen::Vector3d a_world = Eigen::Vector3d::Zero();      // d2/dt2 p_world
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();   // angular velocity, body frame
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  // State at time t seconds; t is clamped to [0, duration()] (at rest outside).
  virtual MotionState at(double t) const = 0;
  virtual double duration() const = 0;
};

// "sweep": a loop-free S-shaped pass (1.8 m) through the room while the view turns 170
//          degrees across the walls and objects, looking 15-25 degrees down.
// "orbit": one full circle (radius 1.2 m) around the low box in the room's centre, looking
//          at it 30 degrees down; ends where it started (a loop closure).
std::vector<std::string> trajectory_names();
// Throws UsageError for an unknown name. duration_s > 0.
std::unique_ptr<Trajectory> make_trajectory(const std::string& name, double duration_s);

// World gravity (z up), m/s^2.
inline const Eigen::Vector3d kGravityWorld{0, 0, -9.81};

}  // namespace slamperf::generate
