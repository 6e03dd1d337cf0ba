#include "runner/run/run_reconstruction.h"

#include <exception>
#include <vector>

#include "runner/cloud/ply_reader.h"
#include "runner/metrics/reconstruction_error.h"
#include "runner/run/final_cloud.h"

namespace slamperf::run {
namespace {

// The ATE's [c R | t] from the block add_accuracy wrote; false when there is none.
bool ate_alignment(const nlohmann::json& block, Eigen::Matrix4d& matrix) {
  const auto ate = block.find("ate");
  if (ate == block.end() || !ate->contains("alignment")) return false;
  const nlohmann::json& m = (*ate)["alignment"]["matrix"];
  for (int i = 0; i < 16; ++i) matrix(i / 4, i % 4) = m[static_cast<size_t>(i)].get<double>();
  return true;
}

}  // namespace

void add_reconstruction(const dataset::Container& container, const std::filesystem::path& output_dir,
                        const std::string& alias, nlohmann::json& block) {
  const dataset::SensorDesc* gt = container.find_sensor(dataset::SensorType::GtPointCloud);
  const std::filesystem::path file = estimated_cloud_file(output_dir, alias);
  if (!gt || !std::filesystem::exists(file)) return;
  Eigen::Matrix4d alignment;
  if (!ate_alignment(block, alignment)) {
    block["rer_error"] = "no trajectory alignment to map the cloud with (" +
                         block.value("accuracy_error", std::string("no ground-truth trajectory")) + ")";
    return;
  }
  try {
    const std::vector<float> model = container.ground_truth_points();
    const std::vector<float> estimate = cloud::read_ply_vertices(file);
    metrics::add_to_json(metrics::reconstruction_error(model, estimate, alignment), block);
  } catch (const std::exception& e) {
    block["rer_error"] = e.what();
  }
}

}  // namespace slamperf::run
