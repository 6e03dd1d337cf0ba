#include "tests/kfusion/sequence_run.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slamperf::test {

SequenceRun run_sequence(const std::string& plugin, const SyntheticSequence& seq,
                         const std::map<std::string, std::string>& params, bool want_cloud,
                         const std::string& output_dir) {
  PluginHarness h(plugin);
  h.set_output_dir(output_dir);
  if (!h.configure(params)) throw std::runtime_error(plugin + ": configure failed");
  if (!h.init({depth_sensor_info(seq.camera)}))
    throw std::runtime_error(plugin + ": init failed: " + (h.logs().empty() ? "" : h.logs().back()));
  SequenceRun run;
  for (size_t i = 0; i < seq.depth.size(); ++i) {
    const bool last = i + 1 == seq.depth.size();
    if (!h.feed(depth_frame(seq, i), want_cloud && last))
      throw std::runtime_error(plugin + ": frame not accepted");
    const slamperf_outputs& o = h.outputs();
    Eigen::Matrix4d T;
    for (int k = 0; k < 16; ++k) T(k / 4, k % 4) = o.T_world_body[k];
    run.poses.push_back(T);
    run.status.push_back(o.tracking_status);
    if (want_cloud && last && o.points_xyz)
      run.cloud.assign(o.points_xyz, o.points_xyz + 3 * o.point_count);
  }
  run.phases = h.phases();
  run.process_ns = h.process_ns();
  run.gpu_memory_peak = h.gpu_memory_peak_bytes();
  run.logs = h.logs();
  return run;
}

double ate_rmse(const SyntheticSequence& seq, const SequenceRun& run) {
  const size_t n = std::min(seq.poses.size(), run.poses.size());
  Eigen::Matrix3Xd est(3, n), gt(3, n);
  for (size_t i = 0; i < n; ++i) {
    est.col(static_cast<Eigen::Index>(i)) = run.poses[i].topRightCorner<3, 1>();
    gt.col(static_cast<Eigen::Index>(i)) = seq.poses[i].topRightCorner<3, 1>();
  }
  const Eigen::Matrix4d T = Eigen::umeyama(est, gt, false);
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = T.topLeftCorner<3, 3>() * est.col(static_cast<Eigen::Index>(i)) +
                              T.topRightCorner<3, 1>();
    sum += (p - gt.col(static_cast<Eigen::Index>(i))).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(n));
}

int lost_frames(const SequenceRun& run) {
  return static_cast<int>(std::count_if(run.status.begin(), run.status.end(),
                                        [](uint32_t s) { return s != SLAMPERF_TRACKING_OK; }));
}

PoseDifference max_pose_difference(const SequenceRun& a, const SequenceRun& b) {
  PoseDifference d;
  const size_t n = std::min(a.poses.size(), b.poses.size());
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Matrix4d D = a.poses[i].inverse() * b.poses[i];
    d.max_translation_m = std::max(d.max_translation_m, D.topRightCorner<3, 1>().norm());
    const double c = std::clamp((D.topLeftCorner<3, 3>().trace() - 1) / 2, -1.0, 1.0);
    d.max_rotation_deg = std::max(d.max_rotation_deg, std::acos(c) * 180 / 3.14159265358979323846);
  }
  return d;
}

CloudError cloud_error(const SyntheticSequence& seq, const std::vector<float>& xyz) {
  CloudError e;
  std::vector<double> d;
  for (size_t i = 0; i + 2 < xyz.size(); i += 3)
    d.push_back(distance_to_scene(seq, Eigen::Vector3d(xyz[i], xyz[i + 1], xyz[i + 2])));
  e.points = d.size();
  if (d.empty()) return e;
  std::sort(d.begin(), d.end());
  e.median_m = d[d.size() / 2];
  e.p90_m = d[d.size() * 9 / 10];
  return e;
}

}  // namespace slamperf::test
