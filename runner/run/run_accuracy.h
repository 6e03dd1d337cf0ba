// Accuracy blocks of summary.json, computed after an algorithm finished (never in the timed
// window) with the metrics library: "ate" and "rpe" as `slamperf eval --json` (SE(3) for
// RGB-D/stereo, Sim(3) for monocular) and SLAMBench's first-frame-aligned mean ATE.
#pragma once

#include <nlohmann/json.hpp>

#include "runner/dataset/container.h"
#include "runner/trajectory/trajectory.h"

namespace slamperf::run {

// Ground truth of the container as body poses T_world_body (the GT sensor's T_body_sensor
// removed); empty if the dataset has none.
Trajectory ground_truth_trajectory(const dataset::Container& container);

// Adds "ate", "rpe", "slambench_mean_ate_m" (or "accuracy_error") to `block`.
void add_accuracy(const Trajectory& ground_truth, const Trajectory& estimate, bool monocular,
                  nlohmann::json& block);

}  // namespace slamperf::run
