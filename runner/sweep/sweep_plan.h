// A sweep plan (YAML): datasets x algorithms (with parameter sets) x boards x repeats, plus the
// run options every run gets. Parsing checks everything that can be checked without a board:
// each mistake is one UsageError naming PLAN:line and the key.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace slamperf::sweep {

struct PlanDataset {
  std::filesystem::path path;  // resolved against the plan's folder
  std::string name;            // the results' <dataset> folder: file name without .spseq
  int line = 0;
};

struct PlanAlgorithm {
  std::string alias, plugin;
  std::vector<std::pair<std::string, std::string>> params;  // in the plan's order
  int line = 0;
};

struct PlanBoard {
  std::string name, profile;
  std::string host;            // "local" or user@host[:port]
  std::string dest = "slamperf";
  std::string identity;
  int line = 0;
  bool local() const { return host == "local"; }
};

struct SweepPlan {
  std::filesystem::path file;
  std::vector<PlanDataset> datasets;
  std::vector<PlanAlgorithm> algorithms;
  std::vector<PlanBoard> boards;
  int repeats = 1;
  std::vector<std::string> run_options;
};

SweepPlan parse_plan(const std::filesystem::path& file);
SweepPlan parse_plan_text(const std::string& yaml, const std::filesystem::path& file);

// The `boards:` list of a YAML file, checked as in a plan (`explore --boards`): a plan itself
// serves, its other keys ignored.
std::vector<PlanBoard> parse_boards_file(const std::filesystem::path& file);
std::vector<PlanBoard> parse_boards_text(const std::string& yaml, const std::filesystem::path& file);

}  // namespace slamperf::sweep
