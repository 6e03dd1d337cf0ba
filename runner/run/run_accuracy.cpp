#include "runner/run/run_accuracy.h"

#include <exception>

#include "runner/metrics/evaluate.h"

namespace slamperf::run {

Trajectory ground_truth_trajectory(const dataset::Container& container) {
  Trajectory t;
  const dataset::SensorDesc* gt = container.find_sensor(dataset::SensorType::GtTrajectory);
  if (!gt) return t;
  Eigen::Matrix4d body_sensor;
  for (int i = 0; i < 16; ++i) body_sensor(i / 4, i % 4) = gt->T_body_sensor[static_cast<size_t>(i)];
  Eigen::Isometry3d T_body_gt;
  T_body_gt.matrix() = body_sensor;
  const Eigen::Isometry3d T_gt_body = T_body_gt.inverse();
  for (const auto& [stamp, sample] : container.ground_truth()) {
    Eigen::Isometry3d T_world_gt = Eigen::Isometry3d::Identity();
    T_world_gt.linear() =
        Eigen::Quaterniond(sample.q[3], sample.q[0], sample.q[1], sample.q[2]).normalized().toRotationMatrix();
    T_world_gt.translation() = Eigen::Vector3d(sample.t[0], sample.t[1], sample.t[2]);
    t.push_back(stamp, T_world_gt * T_gt_body);
  }
  return t;
}

void add_accuracy(const Trajectory& ground_truth, const Trajectory& estimate, bool monocular,
                  nlohmann::json& block) {
  if (ground_truth.empty()) return;
  if (estimate.empty()) {
    block["accuracy_error"] = "no pose was estimated";
    return;
  }
  metrics::EvalOptions options;
  options.align = monocular ? metrics::Align::Sim3 : metrics::Align::SE3;
  try {
    auto result = metrics::evaluate(ground_truth, estimate, options);
    auto j = metrics::to_json(result);
    nlohmann::json ate = j["ape"];
    ate["n"] = j["n"];
    ate["alignment"] = j["alignment"];
    ate["ref_poses"] = j.value("ref_poses", nlohmann::json(nullptr));
    ate["est_poses"] = j.value("est_poses", nlohmann::json(nullptr));
    ate["est_skipped"] = j.value("est_skipped", nlohmann::json(nullptr));
    block["ate"] = ate;
    block["rpe"] = j["rpe"];
    block["slambench_mean_ate_m"] = result.slambench_mean_ate;
  } catch (const std::exception& e) {
    block["accuracy_error"] = e.what();
  }
}

}  // namespace slamperf::run
