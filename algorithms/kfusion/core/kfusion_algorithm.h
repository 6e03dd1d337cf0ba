// The slamperf plugin side of KinectFusion, shared by kfusion-cpp and kfusion-opencl: sensor
// checks, depth frames, phases, outputs (pose, status, surface cloud, rendering).
#pragma once

#include "kfusion_config.h"
#include "pipeline.h"

#include <slamperf/plugin.hpp>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <vector>

namespace slamperf::kfusion {

using BackendFactory = std::function<std::unique_ptr<Backend>(const BackendSetup&)>;

class KFusionAlgorithm : public Algorithm {
 public:
  explicit KFusionAlgorithm(Host host);

  bool init(std::span<const slamperf_sensor_info> sensors) override;
  bool update_frame(const slamperf_frame& frame) override;
  bool process_once() override;
  bool update_outputs(slamperf_outputs& outputs) override;

 protected:
  // Creates the back-end once parameters are final (called from init).
  virtual std::unique_ptr<Backend> make_backend(const BackendSetup& setup) = 0;

 private:
  Config config_;
  std::unique_ptr<Pipeline> pipeline_;
  uint32_t depth_sensor_id_ = 0;
  ImageSize input_;
  float metres_per_unit_ = 0;
  Eigen::Matrix4d T_body_sensor_ = Eigen::Matrix4d::Identity();
  std::vector<uint16_t> depth_;  // copy of the latest depth frame, input size, packed
  int64_t depth_timestamp_ns_ = 0;
  FrameOutcome last_{};
  int32_t phase_ids_[kPhaseCount] = {};
  PhaseHooks hooks_;
  std::vector<float> cloud_;
};

}  // namespace slamperf::kfusion
