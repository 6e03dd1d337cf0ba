#include "runner/generate/sensor_models.h"

#include <algorithm>
#include <cmath>

#include "runner/generate/hash_random.h"

namespace slamperf::generate {
namespace {

uint64_t pixel_key(uint64_t key, size_t pixel, uint64_t channel) {
  return hash_combine(key, pixel * 4 + channel);
}

uint8_t to_byte(double x) { return static_cast<uint8_t>(std::clamp(std::lround(x), 0L, 255L)); }

// True if a 4-neighbour is closer by more than `fraction` of z (this pixel is in its shadow).
bool behind_edge(const RenderedView& view, int u, int v, double fraction) {
  const float z = view.depth[static_cast<size_t>(v) * view.width + u];
  static constexpr int kDu[4] = {1, -1, 0, 0}, kDv[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int nu = u + kDu[k], nv = v + kDv[k];
    if (nu < 0 || nv < 0 || nu >= view.width || nv >= view.height) continue;
    const float zn = view.depth[static_cast<size_t>(nv) * view.width + nu];
    if (zn > 0 && z - zn > fraction * z) return true;
  }
  return false;
}

}  // namespace

void encode_depth(const RenderedView& view, const DepthSensorModel& model, uint64_t noise_key,
                  std::vector<uint16_t>& out) {
  const size_t n = view.depth.size();
  out.resize(n);
  const double bf = model.ir_baseline_m * model.focal_px;
  for (int v = 0; v < view.height; ++v)
    for (int u = 0; u < view.width; ++u) {
      const size_t i = static_cast<size_t>(v) * view.width + u;
      double z = view.depth[i];
      if (z > 0 && model.kinect_noise) {
        if (view.incidence[i] < model.min_incidence || behind_edge(view, u, v, model.edge_jump_fraction)) {
          z = 0;
        } else {
          z += kinect_depth_sigma(z) * gaussian(pixel_key(noise_key, i, 0));
          const double disparity = std::round(bf / z / model.disparity_step_px) * model.disparity_step_px;
          z = disparity > 0 ? bf / disparity : 0;
        }
      }
      if (z < model.min_depth_m || z > model.max_depth_m) z = 0;
      out[i] = static_cast<uint16_t>(std::min(65535L, std::lround(z * model.scale)));
    }
}

void encode_rgb(const RenderedView& view, double sigma, uint64_t noise_key, std::vector<uint8_t>& out) {
  out.resize(view.colour.size());
  for (size_t i = 0; i < view.colour.size(); ++i) {
    double c = view.colour[i];
    if (sigma > 0) c += sigma * gaussian(pixel_key(noise_key, i / 3, 1 + i % 3));
    out[i] = to_byte(c);
  }
}

void encode_grey(const RenderedView& view, double sigma, uint64_t noise_key, std::vector<uint8_t>& out) {
  out.resize(view.depth.size());
  for (size_t i = 0; i < out.size(); ++i) {
    double g = 0.299 * view.colour[3 * i] + 0.587 * view.colour[3 * i + 1] + 0.114 * view.colour[3 * i + 2];
    if (sigma > 0) g += sigma * gaussian(pixel_key(noise_key, i, 0));
    out[i] = to_byte(g);
  }
}

void exact_imu(const MotionState& state, double gyro[3], double accel[3]) {
  const Eigen::Vector3d f = state.R_world_body.transpose() * (state.a_world - kGravityWorld);
  for (int k = 0; k < 3; ++k) {
    gyro[k] = state.omega_body[k];
    accel[k] = f[k];
  }
}

ImuNoiseGenerator::ImuNoiseGenerator(const ImuNoiseModel& model, double rate_hz, uint64_t key)
    : model_(model), dt_(1.0 / rate_hz), key_(key) {}

void ImuNoiseGenerator::apply(uint64_t sample_index, double gyro[3], double accel[3]) {
  // Discrete-time equivalents: white noise sigma_d = density / sqrt(dt); bias random walk
  // step sigma = rw * sqrt(dt).
  const double sqrt_dt = std::sqrt(dt_);
  const uint64_t base = hash_combine(key_, sample_index);
  for (int k = 0; k < 3; ++k) {
    gyro_bias_[k] += model_.gyro_random_walk * sqrt_dt * gaussian(hash_combine(base, 0 + k));
    accel_bias_[k] += model_.accel_random_walk * sqrt_dt * gaussian(hash_combine(base, 3 + k));
    gyro[k] += gyro_bias_[k] + model_.gyro_noise_density / sqrt_dt * gaussian(hash_combine(base, 6 + k));
    accel[k] += accel_bias_[k] + model_.accel_noise_density / sqrt_dt * gaussian(hash_combine(base, 9 + k));
  }
}

}  // namespace slamperf::generate
