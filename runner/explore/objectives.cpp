#include "runner/explore/objectives.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "runner/common/error.h"
#include "runner/explore/search_space.h"

namespace fs = std::filesystem;

namespace slamperf::explore {
namespace {

struct MetricInfo {
  Metric metric;
  const char* name;
  bool maximise;
  const char* unit;
};
constexpr MetricInfo kMetrics[] = {{Metric::Fps, "fps", true, "frames/s"},
                                   {Metric::Ate, "ate", false, "m"},
                                   {Metric::Energy, "energy", false, "J/frame"},
                                   {Metric::Rer, "rer", false, "m"},
                                   {Metric::Heap, "heap", false, "bytes"}};

const MetricInfo* find_metric(const std::string& name) {
  for (const auto& m : kMetrics)
    if (name == m.name) return &m;
  return nullptr;
}

std::string known_names() { return "fps, ate, energy, rer, heap"; }

std::optional<nlohmann::json> read_summary(const fs::path& run_dir) {
  std::ifstream in(run_dir / "summary.json");
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  auto j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

std::optional<double> number_at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* node = &j;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return std::nullopt;
    node = &(*node)[key];
  }
  if (!node->is_number()) return std::nullopt;
  return node->get<double>();
}

std::optional<double> metric_value(const nlohmann::json& algorithm, Metric metric) {
  switch (metric) {
    case Metric::Fps: return number_at(algorithm, {"fps"});
    case Metric::Ate: return number_at(algorithm, {"ate", "rmse"});
    case Metric::Energy: return number_at(algorithm, {"energy", "scope_total", "J_per_frame_mean"});
    case Metric::Rer: return number_at(algorithm, {"rer", "mean"});
    case Metric::Heap: return number_at(algorithm, {"memory", "heap_peak_bytes"});
  }
  return std::nullopt;
}

std::string why_missing(const nlohmann::json& algorithm, Metric metric) {
  const char* key = metric == Metric::Ate ? "accuracy_error" : metric == Metric::Rer ? "rer_error" : nullptr;
  if (key && algorithm.contains(key) && algorithm[key].is_string()) return algorithm[key].get<std::string>();
  return "not in summary.json";
}

}  // namespace

std::string last_log_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

bool Constraint::holds(double value) const {
  if (op == "<=") return value <= bound;
  if (op == "<") return value < bound;
  if (op == ">=") return value >= bound;
  return value > bound;
}

std::vector<Objective> parse_objectives(const std::string& list) {
  std::vector<Objective> out;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    const MetricInfo* m = find_metric(name);
    if (!m) throw UsageError("--objectives: unknown objective '" + name + "' (valid: " + known_names() + ")");
    for (const auto& o : out)
      if (o.name == name) throw UsageError("--objectives: '" + name + "' is given twice");
    out.push_back({m->metric, m->name, m->maximise, m->unit});
  }
  if (out.size() < 2) throw UsageError("--objectives: name at least two objectives, e.g. fps,ate (got '" + list + "')");
  return out;
}

Constraint parse_constraint(const std::string& text) {
  size_t at = text.find_first_of("<>");
  if (at == std::string::npos || at == 0)
    throw UsageError("--constraint '" + text + "': expected NAME<=VALUE or NAME>=VALUE, e.g. 'ate<=0.05'");
  Constraint c;
  c.text = text;
  c.name = text.substr(0, at);
  c.op = text.substr(at, at + 1 < text.size() && text[at + 1] == '=' ? 2 : 1);
  const MetricInfo* m = find_metric(c.name);
  if (!m) throw UsageError("--constraint '" + text + "': unknown quantity '" + c.name + "' (valid: " + known_names() + ")");
  c.metric = m->metric;
  const std::string value = text.substr(at + c.op.size());
  char* end = nullptr;
  errno = 0;
  c.bound = std::strtod(value.c_str(), &end);
  if (value.empty() || errno != 0 || end != value.c_str() + value.size() || !std::isfinite(c.bound))
    throw UsageError("--constraint '" + text + "': '" + value + "' is not a number (in " + m->unit + ")");
  return c;
}

void require_measurable(const std::string& name, Metric metric, const Measurable& m, const std::string& option) {
  if (metric == Metric::Ate && !m.ground_truth)
    throw UsageError(option + ": " + name + " needs ground truth, and the dataset has no ground-truth trajectory");
  if (metric == Metric::Rer && !m.gt_cloud)
    throw UsageError(option + ": " + name + " needs a ground-truth point cloud, and the dataset has none");
  if (metric == Metric::Energy && !m.power)
    throw UsageError(option + ": " + name + " needs --power among the run options (after --)");
}

bool run_finished(const fs::path& run_dir) {
  auto summary = read_summary(run_dir);
  if (!summary) return false;
  const std::string status = summary->value("status", "");
  return status == "ok" || status == "failed";
}

TrialScore score_run(const fs::path& run_dir, int exit_code, const fs::path& log,
                     const std::vector<Objective>& objectives, const std::vector<Constraint>& constraints) {
  TrialScore score;
  score.values.resize(objectives.size());
  auto summary = read_summary(run_dir);
  const nlohmann::json* algorithm = nullptr;
  if (summary && (*summary)["algorithms"].is_array() && !(*summary)["algorithms"].empty())
    algorithm = &(*summary)["algorithms"][0];
  if (!algorithm) {
    std::string why = exit_code > 128 ? std::string("run killed by signal ") + std::to_string(exit_code - 128) + " (" +
                                            strsignal(exit_code - 128) + ")"
                                      : "run failed (exit " + std::to_string(exit_code) + ")";
    const std::string line = last_log_line(log);
    score.reason = line.empty() ? why : why + ": " + line;
    return score;
  }
  for (size_t i = 0; i < objectives.size(); ++i) score.values[i] = metric_value(*algorithm, objectives[i].metric);

  const std::string status = algorithm->value("status", "");
  if (status != "ok") {
    std::string error = (*algorithm)["error"].is_string() ? (*algorithm)["error"].get<std::string>() : "";
    score.reason = status + (error.empty() ? "" : ": " + error);
    return score;
  }
  const auto processed = number_at(*algorithm, {"frames", "processed"}).value_or(0);
  const auto lost = number_at(*algorithm, {"frames", "lost"}).value_or(0);
  if (processed <= 0) {
    score.reason = "no frame processed";
    return score;
  }
  if (lost * 10 > processed) {
    score.reason = "tracking lost in " + format_value(lost) + " of " + format_value(processed) + " frames";
    return score;
  }
  for (size_t i = 0; i < objectives.size(); ++i)
    if (!score.values[i]) {
      score.reason = "no " + objectives[i].name + ": " + why_missing(*algorithm, objectives[i].metric);
      return score;
    }
  for (const auto& c : constraints) {
    const auto v = metric_value(*algorithm, c.metric);
    if (!v) {
      score.reason = "constraint " + c.text + ": no " + c.name + ": " + why_missing(*algorithm, c.metric);
      return score;
    }
    if (!c.holds(*v)) {
      score.reason = "constraint " + c.text + " broken (" + c.name + " " + format_value(*v) + ")";
      return score;
    }
  }
  score.feasible = true;
  return score;
}

}  // namespace slamperf::explore
