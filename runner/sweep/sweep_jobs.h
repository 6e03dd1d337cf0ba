// A plan expanded into jobs: one `slamperf run` per board x dataset x algorithm x repeat, with
// its result folder DIR/<board>/<dataset>/<alias>/<repeat>/ (repeats count from 1), and the
// checks that need the boards (profile, plugin, the deployed bundle) before anything runs.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/sweep/job_engine.h"
#include "runner/sweep/sweep_plan.h"

namespace slamperf::sweep {

// The engine's files inside the sweep folder.
std::filesystem::path engine_dir(const std::filesystem::path& out);

// Throws UsageError naming PLAN:line for an unknown profile or plugin, and for a remote board
// that no host serves (unreachable, no bundle in dest, or a bundle deployed for another profile).
void check_boards(const SweepPlan& plan);
// The board part of check_boards, for the boards listed in `file` (a plan or explore's --boards).
void check_board_list(const std::filesystem::path& file, const std::vector<PlanBoard>& boards);

// A job's argv for `board`: `run` itself on a `host: local` board, else `run` through
// `slamperf remote` with the board's host, dest and identity.
std::vector<std::string> board_job_argv(const PlanBoard& board, const std::vector<std::string>& run);

JobBatch expand_jobs(const SweepPlan& plan, const std::filesystem::path& out);

// sweep.json: the plan's jobs with their board, profile, dataset, alias, plugin, params and
// repeat (what `slamperf report` groups by), and the marker of a sweep folder.
nlohmann::json sweep_record(const SweepPlan& plan, const JobBatch& batch, EngineKind engine);

}  // namespace slamperf::sweep
