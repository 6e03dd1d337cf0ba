// Everything the generator produces for one camera frame, from the trajectory and the scene.
#pragma once

#include <cstdint>
#include <vector>

#include "runner/generate/generator.h"
#include "runner/generate/renderer.h"
#include "runner/generate/scene.h"
#include "runner/generate/sensor_models.h"
#include "runner/generate/trajectory.h"

namespace slamperf::generate {

struct FrameImages {
  MotionState state;
  std::vector<uint8_t> rgb;     // RGB8
  std::vector<uint16_t> depth;  // raw units
  std::vector<uint8_t> grey0, grey1;  // stereo only
  RenderedView view0, view1;    // scratch, reused
};

class FrameSynthesizer {
 public:
  FrameSynthesizer(const GeneratorOptions& options, const Scene& scene, const Trajectory& trajectory);

  // Thread-safe (const); `out` is reused across calls to avoid reallocation.
  void synthesize(int frame_index, FrameImages& out) const;

  PinholeCamera camera() const { return camera_; }
  const DepthSensorModel& depth_model() const { return depth_model_; }
  // cam1's origin in the body frame.
  Eigen::Vector3d stereo_offset() const { return {options_.stereo_baseline_m, 0, 0}; }

 private:
  const GeneratorOptions& options_;
  const Scene& scene_;
  const Trajectory& trajectory_;
  PinholeCamera camera_;
  DepthSensorModel depth_model_;
  bool noisy_;
};

// Sensor-noise key streams, so that every sensor draws independent noise.
enum class NoiseStream : uint64_t { Depth = 1, Rgb = 2, Grey0 = 3, Grey1 = 4, Imu = 5 };
uint64_t noise_key(uint64_t seed, NoiseStream stream, uint64_t frame);

}  // namespace slamperf::generate
