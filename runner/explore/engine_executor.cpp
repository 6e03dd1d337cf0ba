#include "runner/explore/engine_executor.h"

#include <map>

#include "runner/common/error.h"
#include "runner/common/printable.h"
#include "runner/sweep/sweep_jobs.h"

namespace fs = std::filesystem;

namespace slamperf::explore {
namespace {

class EngineExecutor final : public TrialExecutor {
 public:
  EngineExecutor(sweep::EngineKind engine, std::vector<sweep::PlanBoard> boards, fs::path work_dir)
      : engine_(engine), boards_(std::move(boards)), work_dir_(std::move(work_dir)) {}

  void run(const std::vector<TrialJob>& trials, const std::function<void(const TrialDone&)>& done) override {
    if (trials.empty()) return;
    const sweep::JobBatch batch = to_batch(trials);
    // attempts.tsv holds every batch of the campaign: this batch's records come after these.
    const size_t earlier = sweep::read_attempts(work_dir_).size();
    // A job appends to its log: a trial run again starts a new one, as the local engine does.
    for (const TrialJob& trial : trials) {
      std::error_code ec;
      fs::remove(trial.log, ec);
    }
    sweep::run_batch(engine_, batch);
    const auto attempts = sweep::read_attempts(work_dir_);
    std::map<size_t, int> exit_codes;  // the last ended attempt of each job
    for (size_t i = earlier; i < attempts.size(); ++i)
      if (attempts[i].end_ns != 0) exit_codes[attempts[i].index] = attempts[i].exit_code;
    std::vector<size_t> unrun;
    for (size_t i = 0; i < trials.size(); ++i) {
      const auto code = exit_codes.find(i);
      if (code == exit_codes.end()) {
        unrun.push_back(i);
        continue;
      }
      done({trials[i].trial, code->second});
    }
    if (!unrun.empty()) {  // not the trial's result: a re-run of explore runs it again
      throw UserError("explore --engine " + std::string(sweep::to_string(engine_)) + ": trial " +
                      std::to_string(trials[unrun.front()].trial) + " did not run (see " +
                      printable(work_dir_.string()) + "); re-run explore to resume");
    }
  }

 private:
  sweep::JobBatch to_batch(const std::vector<TrialJob>& trials) const {
    sweep::JobBatch batch;
    batch.work_dir = work_dir_;
    batch.name = "trials-" + std::to_string(trials.front().trial) + "-" + std::to_string(trials.back().trial);
    for (const auto& board : boards_) batch.boards.push_back(board.name);
    // The boards in turn, starting from the first trial's number: a batch never puts two trials
    // on one board while another is free, and batches of one (tpe, a resume) still use them all.
    const auto first = static_cast<size_t>(trials.front().trial);
    for (size_t i = 0; i < trials.size(); ++i) {
      const sweep::PlanBoard& board = boards_[(first + i) % boards_.size()];
      // argv[0] is this executable: the engines start their own.
      std::vector<std::string> run(trials[i].argv.begin() + 1, trials[i].argv.end());
      run.insert(run.begin() + 1, {"--board", board.profile});
      const std::vector<std::string> argv = sweep::board_job_argv(board, run);
      // The job's output goes straight to the trial's log, where the campaign reads it, also
      // for a trial that finishes but is recorded only by the next explore (a kill between).
      batch.jobs.push_back({std::to_string(trials[i].trial), board.name, argv, fs::absolute(trials[i].run_dir),
                            fs::absolute(trials[i].log)});
    }
    return batch;
  }

  sweep::EngineKind engine_;
  std::vector<sweep::PlanBoard> boards_;
  fs::path work_dir_;
};

}  // namespace

fs::path engine_work_dir(const fs::path& campaign_dir) { return fs::absolute(campaign_dir / ".engine").lexically_normal(); }

std::unique_ptr<TrialExecutor> make_engine_executor(sweep::EngineKind engine, const fs::path& boards_file,
                                                    const std::vector<sweep::PlanBoard>& boards,
                                                    const fs::path& campaign_dir) {
  std::vector<std::string> names;
  for (const auto& board : boards) names.push_back(board.name);
  sweep::check_engine(engine, names);
  sweep::check_board_list(boards_file, boards);
  return std::make_unique<EngineExecutor>(engine, boards, engine_work_dir(campaign_dir));
}

}  // namespace slamperf::explore
