// The motion-only BA of a frame over its matched map points: the observations built from the
// frame's matches (pinhole position, right column, its level's variance), the pose refined from
// frame.T_cw and the matches the BA rejected marked in frame.outlier.
#pragma once

#include "camera.h"
#include "frame.h"
#include "map.h"
#include "pose_optimizer.h"

#include <vector>

namespace slamperf::sparse_orb {

// Returns the inliers; 0 (the frame untouched) when fewer than `min_matches` are matched.
// `observations` and `observed_feature` are scratch, kept by the caller to reuse their storage.
int optimise_frame_pose(Frame& frame, const Map& map, const Camera& camera, const ScaleLevels& levels,
                        const PoseSolverSettings& solver, int min_matches,
                        std::vector<PoseObservation>& observations, std::vector<int>& observed_feature);

}  // namespace slamperf::sparse_orb
