// What a trial is scored on: the objectives named by --objectives (fps is maximised, the others
// minimised), the --constraint bounds, and the reading of one finished `slamperf run` result
// directory into values or the reason it is infeasible.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace slamperf::explore {

enum class Metric { Fps, Ate, Energy, Rer, Heap };

struct Objective {
  Metric metric;
  std::string name;  // as on the command line: fps, ate, energy, rer, heap
  bool maximise = false;
  const char* unit;  // frames/s, m, J/frame, m, bytes
};

struct Constraint {
  Metric metric;
  std::string name, op, text;  // op: <=, <, >=, >
  double bound = 0;
  bool holds(double value) const;
};

// "fps,ate"; throws UsageError for an unknown or repeated name, or fewer than two.
std::vector<Objective> parse_objectives(const std::string& list);
// "ate<=0.05"; throws UsageError.
Constraint parse_constraint(const std::string& text);

// What the dataset and the run options can give, checked before anything runs.
struct Measurable {
  bool ground_truth = false;  // the dataset has a ground-truth trajectory (ate)
  bool gt_cloud = false;      // the dataset has a ground-truth point cloud (rer)
  bool power = false;         // --power is among the run options (energy)
};
// Throws UsageError naming `option` when `metric` cannot be measured.
void require_measurable(const std::string& name, Metric metric, const Measurable& m, const std::string& option);

// A trial's result: the values of `objectives` (in their units) or why it is infeasible.
struct TrialScore {
  bool feasible = false;
  std::string reason;                         // empty when feasible
  std::vector<std::optional<double>> values;  // one per objective; absent when not measured
};

// True when `run_dir` holds a finished run (summary.json says ok, failed or crashed...): not
// one that was still running or was interrupted, which is run again.
bool run_finished(const std::filesystem::path& run_dir);

// The last non-empty line of a run's log (its error, when it failed before summary.json).
std::string last_log_line(const std::filesystem::path& log);

// Scores a finished run. `exit_code` of the run (-1: unknown, read back on resume); `log`:
// the run's output, whose last line explains a run without summary.json.
TrialScore score_run(const std::filesystem::path& run_dir, int exit_code, const std::filesystem::path& log,
                     const std::vector<Objective>& objectives, const std::vector<Constraint>& constraints);

}  // namespace slamperf::explore
