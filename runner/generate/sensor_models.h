// Turn noise-free renders into sensor frames: depth uint16, RGB8, grey8 and IMU samples,
// exact or with a Kinect-like noise model. Noise is counter-based (hash_random.h): a pixel's
// noise depends only on (seed, frame, sensor, pixel), never on threads or order.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "runner/generate/renderer.h"
#include "runner/generate/trajectory.h"

namespace slamperf::generate {

struct DepthSensorModel {
  double scale = 5000;  // raw units per metre
  double min_depth_m = 0.4, max_depth_m = 8.0;
  bool kinect_noise = false;
  double focal_px = 525;  // for the disparity quantisation
  // Kinect v1 structured-light figures (Khoshelham & Elberink 2012; Nguyen et al. 2012).
  double ir_baseline_m = 0.075;
  double disparity_step_px = 1.0 / 8.0;
  double edge_jump_fraction = 0.05;  // far side of a jump > 5 % of z is lost (IR shadow)
  double min_incidence = 0.15;       // grazing surfaces (> ~81 degrees) return nothing
};

// Axial sigma of Kinect depth noise at depth z (Nguyen, Izadi, Lovell 2012, eq. 6).
inline double kinect_depth_sigma(double z) { return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4); }

// Depth frame. With kinect_noise: pixels on the far side of depth discontinuities and at
// grazing angles are dropped, then Gaussian axial noise, then disparity quantisation.
void encode_depth(const RenderedView& view, const DepthSensorModel& model, uint64_t noise_key,
                  std::vector<uint16_t>& out);

// RGB8 / grey8 (ITU-R 601 luma). rgb_sigma > 0 adds Gaussian noise of that many grey levels.
void encode_rgb(const RenderedView& view, double sigma, uint64_t noise_key, std::vector<uint8_t>& out);
void encode_grey(const RenderedView& view, double sigma, uint64_t noise_key, std::vector<uint8_t>& out);

// IMU noise parameters (continuous-time densities) and a random-walk bias state.
struct ImuNoiseModel {
  double gyro_noise_density = 0;   // rad/s/sqrt(Hz)
  double gyro_random_walk = 0;     // rad/s^2/sqrt(Hz)
  double accel_noise_density = 0;  // m/s^2/sqrt(Hz)
  double accel_random_walk = 0;    // m/s^3/sqrt(Hz)
};
// ADIS16448 datasheet figures as used by EuRoC MAV.
constexpr ImuNoiseModel kAdis16448{1.6968e-4, 1.9393e-5, 2.0e-3, 3.0e-3};

// Exact IMU reading of a motion state: gyro = body angular velocity, accel = specific force
// R^T (a - g) in the body frame.
void exact_imu(const MotionState& state, double gyro[3], double accel[3]);

// Adds white noise (density * sqrt(rate)) and a random-walk bias, sample by sample.
class ImuNoiseGenerator {
 public:
  ImuNoiseGenerator(const ImuNoiseModel& model, double rate_hz, uint64_t key);
  void apply(uint64_t sample_index, double gyro[3], double accel[3]);

 private:
  ImuNoiseModel model_;
  double dt_;
  uint64_t key_;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero(), accel_bias_ = Eigen::Vector3d::Zero();
};

}  // namespace slamperf::generate
