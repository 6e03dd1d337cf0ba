// The seam between a campaign and whatever runs its trials: a batch of jobs (trial id, the
// `slamperf run` argv, its result directory, its log file) in, each trial reported as it ends.
// `local` runs them as child processes of explore; an engine that runs them elsewhere (GNU
// parallel, Slurm) implements the same interface and leaves each result directory in place.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace slamperf::explore {

struct TrialJob {
  int64_t trial = 0;
  std::vector<std::string> argv;  // argv[0] = the slamperf executable, then "run", ...
  std::filesystem::path run_dir;  // the run's -o (absent or empty when the job starts)
  std::filesystem::path log;      // where the run's stdout and stderr go
};

struct TrialDone {
  int64_t trial = 0;
  int exit_code = -1;  // the run's exit status; 128 + signal when killed
};

class TrialExecutor {
 public:
  virtual ~TrialExecutor() = default;
  // Runs every job of `batch` and calls `done` once per job as it ends (in any order, on the
  // calling thread). Returns when all have ended. Throws UserError when it cannot run them.
  virtual void run(const std::vector<TrialJob>& batch, const std::function<void(const TrialDone&)>& done) = 0;
};

// `--engine local --jobs N`: at most `jobs` runs at once on this machine. Each run is in a
// process group of its own (a terminal's Ctrl-C reaches explore only) and is SIGKILLed by the
// kernel if explore dies, so no orphan writes into a trial directory that a resume reuses.
std::unique_ptr<TrialExecutor> make_local_executor(int jobs);

}  // namespace slamperf::explore
