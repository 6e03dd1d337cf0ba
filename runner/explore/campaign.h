// One `slamperf explore` campaign in its folder: the command it was started with
// (DIR/explore.json), the trials it ran (DIR/trials.csv, DIR/trials/NNNN/), the front
// (DIR/front.json). Trial 0 is the plugin's defaults; the optimiser proposes the others. A
// re-run with the same folder replays the optimiser from the same seed, answers the trials
// already in trials.csv from there and runs only the rest.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "runner/explore/objectives.h"
#include "runner/explore/search_space.h"
#include "runner/explore/trial_executor.h"

namespace slamperf::explore {

struct CampaignSpec {
  std::filesystem::path dir;
  std::filesystem::path slamperf;         // the executable each trial runs
  std::string input;                      // absolute
  std::string algorithm;                  // -a as given
  std::string alias;
  std::vector<std::string> fixed_params;  // -p as given
  std::vector<std::string> run_options;   // after --, passed to every run
  std::vector<std::string> space_specs;   // --space as given
  SearchSpace space;
  ParamValues defaults;                   // every explored parameter's default, as text
  std::vector<Objective> objectives;
  std::vector<Constraint> constraints;
  int64_t budget = 0;
  uint64_t seed = 1;
  std::string optimizer;                  // tpe | nsga2 | random
  size_t batch = 1;                       // trials handed to the executor at once (random search)

  // What must not change between a campaign and its resume (everything but the budget, the
  // engine and the number of jobs).
  nlohmann::json identity() const;
};

// The explore folder kind: a folder with explore.json.
bool is_explore_dir(const std::filesystem::path& dir);

// Checks -o before anything runs: a missing or empty folder starts a campaign, one holding
// this campaign resumes it; any other non-empty folder, or one holding a campaign started
// with another command, is refused (UsageError). Returns true when resuming.
bool check_campaign_dir(const CampaignSpec& spec);

// Runs the campaign to its budget. Returns the exit status (0).
int run_campaign(const CampaignSpec& spec, TrialExecutor& executor);

}  // namespace slamperf::explore
