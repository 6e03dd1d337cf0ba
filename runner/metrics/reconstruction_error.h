// Reconstruction error (SLAMBench's RER) of an estimated point cloud against a ground-truth
// model: the estimate is mapped into the model's frame with the trajectory alignment (the
// SE(3)/Sim(3) of the ATE), then nearest-neighbour distances both ways — estimate to model
// (accuracy, "rer") and model to estimate (completeness). Pure math: no file I/O.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <span>

#include "runner/metrics/cloud_distances.h"

namespace slamperf::metrics {

struct ReconstructionOptions {
  // A cloud with more finite points than this is queried at this many points, taken at evenly
  // spaced indices (i * N / max for i < max): deterministic, and unbiased for clouds whose
  // point order does not follow their error. Nearest neighbours are always searched among all
  // points of the other cloud.
  std::size_t max_query_points = 1'000'000;
  unsigned threads = 0;  // 0: the hardware's
};

struct ReconstructionResult {
  CloudDistanceStats accuracy;      // estimate -> model
  CloudDistanceStats completeness;  // model -> estimate
  std::size_t est_points = 0;       // finite points of each cloud (NaN/inf points are ignored)
  std::size_t ref_points = 0;
};

// `ref`, `est`: x y z triplets; `est_to_ref` ([c R | t; 0 1]) maps an estimate point into the
// model's frame. Throws UserError when either cloud has no finite point.
ReconstructionResult reconstruction_error(std::span<const float> ref, std::span<const float> est,
                                          const Eigen::Matrix4d& est_to_ref,
                                          const ReconstructionOptions& options = {});

// Adds "rer" (estimate -> model) and "completeness" (model -> estimate) to `block`, each
// to_json(CloudDistanceStats) plus "points" (the finite points of the queried cloud).
void add_to_json(const ReconstructionResult& result, nlohmann::json& block);

}  // namespace slamperf::metrics
