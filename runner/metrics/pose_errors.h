// Per-pose (APE) and per-pair (RPE) error terms, as evo defines them (docs/eval.md).
#pragma once
#include <Eigen/Geometry>
#include <cstddef>
#include <utility>
#include <vector>

#include "runner/metrics/alignment.h"

namespace slamperf::metrics {

// Rotation angle in [0, π] of a rotation matrix, as scipy's Rotation.from_matrix(R).magnitude()
// (through the quaternion: 2 atan2(|v|, |w|), accurate for small angles, unlike acos).
double rotation_angle(const Eigen::Matrix3d& rotation);

// APE translation part: ‖t(P_i) − t(Q_i)‖ for matched, aligned poses.
std::vector<double> ape_translation_errors(const Poses& ref, const Poses& est);

using IndexPairs = std::vector<std::pair<std::size_t, std::size_t>>;

// evo's id_pairs_from_delta on the pairing trajectory (the estimate): frames (consecutive:
// ids 0, Δ, 2Δ…; all pairs: (i, i+Δ)) or metres (consecutive: the first pose whose path
// reaches Δ, reset, …; all pairs: j minimising |d_j − d_i − Δ| within Δ·tolerance).
IndexPairs rpe_pairs(const Poses& poses, double delta, RpeUnit unit, bool all_pairs,
                     double relative_tolerance = 0.1);

struct RpeErrors {
  std::vector<double> trans;
  std::vector<double> rot_deg;
};

// E_ij = (Q_i⁻¹ Q_j)⁻¹ (P_i⁻¹ P_j): ‖t(E)‖ and the angle of R(E) in degrees.
RpeErrors rpe_errors(const Poses& ref, const Poses& est, const IndexPairs& pairs);

// SLAMBench's MeanATE: mean ‖t(T P_i) − t(Q_i)‖ with T = Q_0 P_0⁻¹ (first-pose alignment).
double slambench_mean_ate(const Poses& ref, const Poses& est);

}  // namespace slamperf::metrics
