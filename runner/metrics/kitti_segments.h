// KITTI odometry devkit segment errors (its evaluate_odometry.cpp),
// including its float32 arithmetic, so t_rel/r_rel match the devkit's stats.txt.
#pragma once
#include <cstdint>
#include <vector>

#include "runner/metrics/alignment.h"

namespace slamperf::metrics {

struct KittiSegmentError {
  int32_t first_frame = 0;
  float r_err = 0;  // rad / m
  float t_err = 0;  // fraction (m / m)
  float length = 0; // m
  float speed = 0;  // m / s, assuming 10 Hz as the devkit
};

// Segments starting every 10th pose, of 100..800 m of ground-truth path (float32 sums),
// E = (P_first⁻¹ P_last)⁻¹ (Q_first⁻¹ Q_last). `ref` and `est` are matched pose lists.
std::vector<KittiSegmentError> kitti_segment_errors(const Poses& ref, const Poses& est);

// The devkit's pooled means (float32 sums, as saveStats): t_rel [%] and r_rel [deg / 100 m].
struct KittiSummary {
  double t_rel_percent = 0;
  double r_rel_deg_per_100m = 0;
};
KittiSummary kitti_summary(const std::vector<KittiSegmentError>& segments);

}  // namespace slamperf::metrics
