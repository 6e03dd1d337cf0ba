// Runs a KinectFusion plugin over a synthetic sequence through the C ABI and scores it:
// ATE RMSE after SE(3) alignment, lost frames, per-frame pose agreement, cloud distances.
#pragma once

#include "tests/kfusion/plugin_harness.h"
#include "tests/kfusion/synthetic_scene.h"

#include <map>
#include <string>
#include <vector>

namespace slamperf::test {

struct SequenceRun {
  std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>> poses;  // T_world_body
  std::vector<uint32_t> status;
  std::vector<float> cloud;          // world xyz (final frame, when asked)
  std::vector<PhaseTotal> phases;
  int64_t process_ns = 0;            // timed windows, all frames
  int64_t gpu_memory_peak = 0;
  std::vector<std::string> logs;
};

SequenceRun run_sequence(const std::string& plugin, const SyntheticSequence& seq,
                         const std::map<std::string, std::string>& params, bool want_cloud,
                         const std::string& output_dir = "");

// ATE RMSE (metres) of translations after a least-squares SE(3) alignment (Umeyama).
double ate_rmse(const SyntheticSequence& seq, const SequenceRun& run);
int lost_frames(const SequenceRun& run);

struct PoseDifference {
  double max_translation_m = 0;
  double max_rotation_deg = 0;
};
PoseDifference max_pose_difference(const SequenceRun& a, const SequenceRun& b);

// Median and 90th percentile of the cloud's distance to the true surfaces.
struct CloudError {
  size_t points = 0;
  double median_m = 0;
  double p90_m = 0;
};
CloudError cloud_error(const SyntheticSequence& seq, const std::vector<float>& xyz);

}  // namespace slamperf::test
