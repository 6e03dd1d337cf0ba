// `slamperf eval-cloud --ref MODEL.ply --est CLOUD.ply [--align-from RUN_DIR] [--json]`: the
// reconstruction error of a point cloud against a ground-truth model, as `slamperf run` puts
// it into summary.json ("rer", "completeness").
#include <boost/program_options.hpp>
#include <cstdio>
#include <string>

#include "runner/cli/command_registry.h"
#include "runner/cloud/ply_reader.h"
#include "runner/common/error.h"
#include "runner/metrics/reconstruction_error.h"
#include "runner/metrics/recorded_alignment.h"

namespace po = boost::program_options;

namespace slamperf::metrics {
namespace {

void print_row(const char* name, std::size_t points, const CloudDistanceStats& s) {
  std::printf("%-15s %9zu %9zu %10.3f %10.3f %10.3f %6.1f %6.1f %6.1f\n", name, points, s.n, s.mean * 1e3,
              s.median * 1e3, s.rmse * 1e3, s.within_1cm * 100, s.within_2cm * 100, s.within_5cm * 100);
}

std::vector<float> read_cloud(const std::string& path) {
  std::vector<float> xyz = cloud::read_ply_vertices(path);
  if (xyz.empty()) throw UserError(path + ": the point cloud has no vertices");
  return xyz;
}

int evaluate_cloud(const std::string& ref_path, const std::string& est_path, const std::string& run,
                   const std::string& alias, std::size_t max_points, bool json) {
  RecordedAlignment alignment;
  alignment.type = "none";
  if (!run.empty()) alignment = read_recorded_alignment(run, alias, est_path);
  const std::vector<float> ref = read_cloud(ref_path);
  const std::vector<float> est = read_cloud(est_path);
  ReconstructionOptions options;
  options.max_query_points = max_points;
  ReconstructionResult result;
  try {
    result = reconstruction_error(ref, est, alignment.matrix, options);
  } catch (const UserError& e) {
    throw UserError(est_path + " against " + ref_path + ": " + e.what());
  }
  if (json) {
    nlohmann::json j;
    add_to_json(result, j);
    nlohmann::json matrix = nlohmann::json::array();
    for (int i = 0; i < 16; ++i) matrix.push_back(alignment.matrix(i / 4, i % 4));
    j["alignment"] = {{"type", alignment.type}, {"scale", alignment.scale}, {"matrix", matrix},
                      {"from", run.empty() ? nlohmann::json(nullptr) : nlohmann::json(run)},
                      {"alias", run.empty() ? nlohmann::json(nullptr) : nlohmann::json(alignment.alias)}};
    std::printf("%s\n", j.dump().c_str());
    return 0;
  }
  std::printf("model      %s (%zu points)\n", ref_path.c_str(), ref.size() / 3);
  std::printf("estimate   %s (%zu points)\n", est_path.c_str(), est.size() / 3);
  if (run.empty())
    std::printf("alignment  none (the clouds are compared as they are)\n");
  else
    std::printf("alignment  %s, scale %.9f: the ATE alignment of '%s' in %s\n", alignment.type.c_str(),
                alignment.scale, alignment.alias.c_str(), run.c_str());
  std::printf("\n%-15s %9s %9s %10s %10s %10s %6s %6s %6s\n", "distances", "points", "queried", "mean mm",
              "median mm", "rmse mm", "<=1cm", "<=2cm", "<=5cm");
  print_row("rer (est->gt)", result.est_points, result.accuracy);
  print_row("completeness", result.ref_points, result.completeness);
  std::printf("(<=Xcm: %% of the queried points; rer: estimate to nearest model point; completeness: model to\n"
              " nearest estimate point; non-finite points ignored)\n");
  return 0;
}

int run_eval_cloud(cli::Invocation& command) {
  command.usage("--ref MODEL.ply --est CLOUD.ply [--align-from RUN_DIR [--alias A]] [--json]");
  command.about(
      "Reconstruction error: nearest-neighbour distances from the estimated cloud to the model (rer)\n"
      "and from the model to the estimate (completeness), after mapping the estimate with the\n"
      "trajectory alignment a `slamperf run` recorded (none without --align-from). Exit 0, or 2 with\n"
      "one line on bad options or an unusable file.");
  std::string ref, est, run, alias;
  std::size_t max_points = ReconstructionOptions{}.max_query_points;
  bool json = false;
  command.add_options()
      ("ref", po::value(&ref)->required(), "ground-truth model, PLY (its vertices; ascii or binary little-endian)")
      ("est", po::value(&est)->required(), "estimated point cloud, PLY (e.g. a run's <alias>.ply)")
      ("align-from", po::value(&run), "result directory (or its summary.json) whose ATE alignment maps the estimate")
      ("alias", po::value(&alias), "the algorithm in --align-from (default: the stem of --est, else the only one)")
      ("max-points", po::value(&max_points)->default_value(max_points),
       "query at most this many points of each cloud, evenly spaced (0: all)")
      ("json", po::bool_switch(&json), "print one JSON object instead of the table");
  if (!command.parse()) return 0;
  if (!alias.empty() && run.empty()) throw UsageError("--alias needs --align-from");
  try {
    return evaluate_cloud(ref, est, run, alias, max_points, json);
  } catch (const UsageError&) {
    throw;
  } catch (const UserError& e) {
    throw UsageError(e.what());  // every unusable input of this command exits 2
  }
}

}  // namespace
}  // namespace slamperf::metrics

SLAMPERF_COMMAND("eval-cloud", "reconstruction error of a point cloud against a ground-truth model",
                 slamperf::metrics::run_eval_cloud);
