// `explore --engine parallel|slurm --boards FILE`: the trials of a batch run as the jobs of a
// sweep would, through sweep's job engines (sweep/job_engine.h), one trial per board at a time.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "runner/explore/trial_executor.h"
#include "runner/sweep/job_engine.h"
#include "runner/sweep/sweep_plan.h"

namespace slamperf::explore {

// The engine's files (batch files, attempts.tsv, logs, joblog) inside the campaign folder.
std::filesystem::path engine_work_dir(const std::filesystem::path& campaign_dir);

// Checks the engine's programs (sweep::check_engine) and the boards listed in `boards_file`
// (profile known, remote bundle deployed for it) before anything runs: UsageError otherwise.
// Each trial's run gets `--board PROFILE`; a remote board's run goes through `slamperf remote`.
std::unique_ptr<TrialExecutor> make_engine_executor(sweep::EngineKind engine, const std::filesystem::path& boards_file,
                                                    const std::vector<sweep::PlanBoard>& boards,
                                                    const std::filesystem::path& campaign_dir);

}  // namespace slamperf::explore
