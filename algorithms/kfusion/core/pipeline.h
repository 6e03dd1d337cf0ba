// The KinectFusion frame loop, shared by both back-ends: preprocessing, coarse-to-fine ICP
// with the host-side solve and pose check, TSDF integration, raycast, optional rendering.
#pragma once

#include "backend.h"
#include "kfusion_config.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace slamperf::kfusion {

// Hooks around each stage so the plugin can time phases; no-ops by default.
struct PhaseHooks {
  std::function<void(int)> begin = [](int) {};
  std::function<void(int)> end = [](int) {};
};
enum Phase { kPreprocessing, kTracking, kIntegration, kRaycasting, kRendering, kPhaseCount };

struct FrameOutcome {
  bool tracked = true;      // false when the pose check rejected ICP's pose
  bool integrated = false;
  bool rendered = false;
};

class Pipeline {
 public:
  Pipeline(const Config& config, const BackendSetup& setup, std::unique_ptr<Backend> backend);

  // Processes one raw depth image (input size, `stride` pixels per row).
  FrameOutcome process(const uint16_t* raw, size_t stride, float metres_per_unit,
                       const PhaseHooks& hooks);

  // Camera pose in the volume frame, and relative to the first camera.
  const Eigen::Matrix4d& T_volume_camera() const { return T_volume_camera_; }
  Eigen::Matrix4d T_camera0_camera() const;
  const Eigen::Matrix4d& T_volume_camera0() const { return T_volume_camera0_; }

  Backend& backend() { return *backend_; }
  const BackendSetup& setup() const { return setup_; }
  const std::vector<uint8_t>& rendering() const { return rendering_; }
  int frame_index() const { return frame_; }

 private:
  bool track();

  Config config_;
  BackendSetup setup_;
  std::unique_ptr<Backend> backend_;
  Eigen::Matrix4d T_volume_camera0_;
  Eigen::Matrix4d T_volume_camera_;
  Eigen::Matrix4d T_volume_reference_;  // pose of the last raycast
  bool have_reference_ = false;
  int frame_ = 0;
  std::vector<uint8_t> rendering_;
};

}  // namespace slamperf::kfusion
