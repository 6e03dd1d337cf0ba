#include "frame_pose.h"

namespace slamperf::sparse_orb {

int optimise_frame_pose(Frame& frame, const Map& map, const Camera& camera, const ScaleLevels& levels,
                        const PoseSolverSettings& solver, int min_matches,
                        std::vector<PoseObservation>& observations, std::vector<int>& observed_feature) {
  observations.clear();
  observed_feature.clear();
  for (size_t i = 0; i < frame.size(); ++i) {
    if (frame.map_point[i] < 0) continue;
    PoseObservation o;
    o.point_world = map.points[static_cast<size_t>(frame.map_point[i])].position;
    o.u = frame.points[i].x;
    o.v = frame.points[i].y;
    o.u_right = frame.u_right[i];
    o.inv_sigma2 = levels.inv_sigma2[static_cast<size_t>(frame.features.keys[i].octave)];
    observations.push_back(o);
    observed_feature.push_back(static_cast<int>(i));
  }
  if (observations.size() < static_cast<size_t>(min_matches)) return 0;
  Eigen::Isometry3d T = frame.T_cw;
  const int inliers = optimise_pose(observations, camera, T, solver);
  frame.T_cw = T;
  for (size_t k = 0; k < observations.size(); ++k)
    frame.outlier[static_cast<size_t>(observed_feature[k])] = observations[k].outlier ? 1 : 0;
  return inliers;
}

}  // namespace slamperf::sparse_orb
