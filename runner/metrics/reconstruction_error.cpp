#include "runner/metrics/reconstruction_error.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "runner/common/error.h"

namespace slamperf::metrics {
namespace {

// The finite points of `xyz`, each mapped by `transform`.
std::vector<float> finite_points(std::span<const float> xyz, const Eigen::Matrix4d& transform) {
  std::vector<float> out;
  out.reserve(xyz.size() - xyz.size() % 3);
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    const float x = xyz[i], y = xyz[i + 1], z = xyz[i + 2];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) continue;
    const Eigen::Vector4d p = transform * Eigen::Vector4d(x, y, z, 1);
    out.insert(out.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
  }
  return out;
}

// At most `max` points of `xyz`, at evenly spaced indices.
std::vector<float> query_points(const std::vector<float>& xyz, std::size_t max) {
  const std::size_t n = xyz.size() / 3;
  if (max == 0 || n <= max) return xyz;
  std::vector<float> out;
  out.reserve(3 * max);
  for (std::size_t i = 0; i < max; ++i) {
    const auto k = static_cast<std::size_t>(uint64_t{i} * n / max);  // 64 bits: i * n overflows 32
    out.insert(out.end(), {xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]});
  }
  return out;
}

CloudDistanceStats distances(const std::vector<float>& from, const NearestNeighbourIndex& to,
                             const ReconstructionOptions& options) {
  const std::vector<float> queries = query_points(from, options.max_query_points);
  const std::vector<double> d = nearest_distances(queries, to, options.threads);
  return summarize_distances(d);
}

}  // namespace

ReconstructionResult reconstruction_error(std::span<const float> ref, std::span<const float> est,
                                          const Eigen::Matrix4d& est_to_ref, const ReconstructionOptions& options) {
  const std::vector<float> model = finite_points(ref, Eigen::Matrix4d::Identity());
  const std::vector<float> estimate = finite_points(est, est_to_ref);
  if (model.empty()) throw UserError("the ground-truth cloud has no finite point");
  if (estimate.empty()) throw UserError("the estimated cloud has no finite point");
  const NearestNeighbourIndex model_index(model);
  const NearestNeighbourIndex estimate_index(estimate);
  ReconstructionResult r;
  r.ref_points = model.size() / 3;
  r.est_points = estimate.size() / 3;
  r.accuracy = distances(estimate, model_index, options);
  r.completeness = distances(model, estimate_index, options);
  return r;
}

void add_to_json(const ReconstructionResult& result, nlohmann::json& block) {
  block["rer"] = to_json(result.accuracy);
  block["rer"]["points"] = result.est_points;
  block["completeness"] = to_json(result.completeness);
  block["completeness"]["points"] = result.ref_points;
}

}  // namespace slamperf::metrics
