// Aligning the matched estimate to the reference (evo's PoseTrajectory3D.align /
// align_origin).
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "runner/metrics/evaluate.h"

namespace slamperf::metrics {

using Poses = std::vector<Eigen::Isometry3d>;

// Aligns `est` in place to `ref` (same length, matched pairs):
//   SE3:    P ← [R t] P                     (Umeyama without scale)
//   Sim3:   p ← c R p + t, R_P ← R R_P      (translations scaled first, then [R t])
//   Scale:  p ← c p                         (c from the Sim(3) solution; no R, t)
//   Origin: P ← (Q_0 P_0⁻¹) P
//   None:   unchanged.
// Returns the transform applied ([c R | t]; diag(c, c, c, 1) for Scale).
AlignmentResult align_estimate(const Poses& ref, Poses& est, Align align);

}  // namespace slamperf::metrics
