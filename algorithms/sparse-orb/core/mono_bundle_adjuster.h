// Local bundle adjustment of the monocular map: the newest keyframes' poses and the points
// they observe, refined together by Levenberg-Marquardt on the reprojection errors (Huber
// kernel, each observation weighted by its pyramid level's inverse variance), the point blocks
// eliminated by the Schur complement; keyframes outside the window that observe those points
// stay fixed and hold the gauge (the first keyframe when none does). Without it a monocular
// map's points keep the depth errors of their two-view triangulation, and the scale drifts.
#pragma once

#include "camera.h"
#include "map.h"

#include <Eigen/Core>

#include <vector>

namespace slamperf::sparse_orb {

struct BundleObservation {
  int keyframe = 0;
  Eigen::Vector2d pixel;  // pinhole
  double inv_sigma2 = 1;
};

struct BundleSettings {
  int window = 8;         // newest keyframes optimised
  int iterations = 10;    // per round; a second round runs without the kernel after gating
  double chi2 = 5.991;    // 2 dof, 95 %: the kernel's width and the outlier gate
};

// Refines map.keyframes[].T_cw and map.points[].position; `observations[id]` are point id's
// keyframe observations (outliers found are removed from them). Returns the observations kept.
int bundle_adjust_local(const Camera& camera, Map& map, std::vector<std::vector<BundleObservation>>& observations,
                        const BundleSettings& settings = {});

}  // namespace slamperf::sparse_orb
