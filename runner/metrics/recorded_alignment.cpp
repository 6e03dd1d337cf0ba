#include "runner/metrics/recorded_alignment.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "runner/common/error.h"

namespace slamperf::metrics {
namespace fs = std::filesystem;
namespace {

std::string alias_list(const nlohmann::json& algorithms) {
  std::string list;
  for (const auto& a : algorithms)
    list += (list.empty() ? "" : ", ") +
            (a.is_object() && a.contains("alias") && a["alias"].is_string() ? a["alias"].get<std::string>() : "?");
  return list.empty() ? "none" : list;
}

const nlohmann::json& pick_algorithm(const nlohmann::json& algorithms, const std::string& alias,
                                     const fs::path& cloud_file, const std::string& where) {
  auto find = [&](const std::string& name) -> const nlohmann::json* {
    for (const auto& a : algorithms)
      if (a.is_object() && a.contains("alias") && a["alias"] == name) return &a;
    return nullptr;
  };
  if (!alias.empty()) {
    if (const auto* a = find(alias)) return *a;
    throw UserError(where + ": no algorithm '" + alias + "' (algorithms: " + alias_list(algorithms) + ")");
  }
  if (const auto* a = find(cloud_file.stem().string())) return *a;
  if (algorithms.size() == 1 && algorithms[0].is_object()) return algorithms[0];
  throw UserError(where + ": " + std::to_string(algorithms.size()) + " algorithms (" + alias_list(algorithms) +
                  ") and none named like '" + cloud_file.filename().string() + "': name one with --alias");
}

}  // namespace

RecordedAlignment read_recorded_alignment(const fs::path& run, const std::string& alias, const fs::path& cloud_file) {
  const fs::path file = fs::is_directory(run) ? run / "summary.json" : run;
  const std::string where = file.string();
  std::ifstream in(file);
  if (!in) throw UserError(where + ": cannot open (not the result directory of a `slamperf run`?)");
  nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.is_object()) throw UserError(where + ": not valid JSON");
  const auto algorithms = summary.find("algorithms");
  if (algorithms == summary.end() || !algorithms->is_array())
    throw UserError(where + ": no \"algorithms\" array (not a summary.json of `slamperf run`)");
  const nlohmann::json& a = pick_algorithm(*algorithms, alias, cloud_file, where);
  RecordedAlignment r;
  if (a.contains("alias") && a["alias"].is_string()) r.alias = a["alias"].get<std::string>();
  const auto ate = a.find("ate");
  if (ate == a.end() || !ate->is_object() || !ate->contains("alignment")) {
    const std::string why = a.contains("accuracy_error") && a["accuracy_error"].is_string()
                                ? a["accuracy_error"].get<std::string>()
                                : "the dataset has no ground-truth trajectory";
    throw UserError(where + ": algorithm '" + r.alias + "' has no trajectory alignment (" + why + ")");
  }
  const nlohmann::json& alignment = (*ate)["alignment"];
  const auto matrix = alignment.find("matrix");
  if (!alignment.is_object() || matrix == alignment.end() || !matrix->is_array() || matrix->size() != 16)
    throw UserError(where + ": algorithm '" + r.alias + "': ate.alignment.matrix is not 16 numbers");
  for (int i = 0; i < 16; ++i) {
    const auto& v = (*matrix)[static_cast<size_t>(i)];
    if (!v.is_number()) throw UserError(where + ": algorithm '" + r.alias + "': ate.alignment.matrix is not 16 numbers");
    r.matrix(i / 4, i % 4) = v.get<double>();
  }
  if (alignment.contains("type") && alignment["type"].is_string()) r.type = alignment["type"].get<std::string>();
  if (alignment.contains("scale") && alignment["scale"].is_number()) r.scale = alignment["scale"].get<double>();
  return r;
}

}  // namespace slamperf::metrics
