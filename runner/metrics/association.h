// Matching reference and estimated poses by time (evo's rules; docs/eval.md).
#pragma once
#include <cstddef>
#include <vector>

#include "runner/trajectory/trajectory.h"

namespace slamperf::metrics {

// Pairs k: ref.poses[ref_index[k]] ↔ est.poses[est_index[k]].
struct Association {
  std::vector<std::size_t> ref_index;
  std::vector<std::size_t> est_index;
  std::size_t size() const { return ref_index.size(); }
};

// evo (sync.associate_trajectories): from the trajectory with fewer poses (the estimate on a
// tie), each pose takes the nearest stamp of the other (lowest index on ties), accepted when
// |dt| <= max_diff; many-to-one allowed; pairs in the shorter trajectory's order. The offset
// (s) is added to the estimate's stamps. Comparisons in float64 seconds, as evo's.
// Frame-indexed trajectories (KITTI, .log) are matched on equal indices; mixing a
// frame-indexed trajectory with a timed one throws UserError.
Association associate_evo(const Trajectory& ref, const Trajectory& est, double max_diff,
                          double offset);

// TUM associate.py: all pairs with |t_ref - (t_est + offset)| < max_diff (strict), greedily
// accepted in ascending (|dt|, t_ref, t_est) order one-to-one, returned sorted by t_ref.
Association associate_tum(const Trajectory& ref, const Trajectory& est, double max_diff,
                          double offset);

}  // namespace slamperf::metrics
