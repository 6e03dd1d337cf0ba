// The job-running seam shared by `slamperf sweep` and `slamperf explore --engine`: a batch of
// jobs, each one `slamperf run` (or `slamperf remote ... -- run`) pinned to a board, handed to an
// established engine — this process (local), GNU parallel or Slurm — that runs at most one job
// per board at a time. Every engine starts a job as `slamperf sweep --exec-job BATCH --job N`
// (exec_job below), so each job records its begin and end the same way, skips a result that is
// already finished and redoes a half-written one. docs/sweep.md.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace slamperf::sweep {

enum class EngineKind { local, parallel, slurm };
EngineKind parse_engine(const std::string& name);  // throws UsageError naming --engine
const char* to_string(EngineKind kind);

struct Job {
  std::string id;                          // unique in the batch, e.g. "xu4-a/room/orb/1" or "0007"
  std::string board;                       // a name from JobBatch::boards
  std::vector<std::string> argv;           // slamperf's arguments: {"run", ...} or {"remote", ..., "--", "run", ...}
  std::filesystem::path result_dir;        // where the run writes (its -o)
  std::filesystem::path log = {};          // its output; empty: work_dir/logs/<index>.log (job_log)
};

struct JobBatch {
  std::filesystem::path work_dir;          // the engine's files: <name>.json, attempts.tsv, logs, joblog
  // Names the batch file and the Slurm jobs: several batches in one work_dir (explore's
  // generations) need names of their own, so that a job still queued from an interrupted
  // batch never runs a job of the next one.
  std::string name = "batch";
  std::vector<std::string> boards;         // every board a job may name; each runs one job at a time
  std::vector<Job> jobs;
};

// A result folder holds a finished job when its summary.json says "ok" or "failed" (a run that
// was interrupted, killed or is still running says "interrupted"/"running" or has none).
bool job_finished(const std::filesystem::path& result_dir);

// Runs every job of `batch` whose result is not finished yet, with `engine`; returns the number
// of jobs left unfinished (0: all done). Throws UsageError when the engine's programs are
// missing (parallel, sbatch), UserError when the engine itself fails.
int run_batch(EngineKind engine, const JobBatch& batch);

// Where job `index` of `batch` writes its output (appended to: every attempt's).
std::filesystem::path job_log(const JobBatch& batch, size_t index);

// The batch file the engines hand to exec_job (work_dir/<name>.json).
std::filesystem::path batch_file(const JobBatch& batch);
void write_batch(const JobBatch& batch);
JobBatch read_batch(const std::filesystem::path& file);

// One job, as every engine starts it: skips a finished result, removes a half-written one,
// appends "begin" and "end" records (CLOCK_REALTIME ns) to work_dir/attempts.tsv, runs
// `slamperf <argv>` with its output in job_log(). Returns 0 when the job's result
// is finished, else the run's exit status (or 1).
int exec_job(const std::filesystem::path& batch, size_t index);

// One record of attempts.tsv: "begin|end <TAB> index <TAB> board <TAB> ns [<TAB> exit]".
struct Attempt {
  size_t index = 0;
  std::string board;
  long long begin_ns = 0, end_ns = 0;      // end_ns 0: never ended (killed)
  int exit_code = -1;
};
std::vector<Attempt> read_attempts(const std::filesystem::path& work_dir);

// The engines (engine_local.cpp, engine_parallel.cpp, engine_slurm.cpp); `pending` are the
// indices of the unfinished jobs. Each returns once the engine has nothing left to run.
void run_local(const JobBatch& batch, const std::vector<size_t>& pending);
void run_parallel(const JobBatch& batch, const std::vector<size_t>& pending);
void run_slurm(const JobBatch& batch, const std::vector<size_t>& pending);
void check_slurm(const std::vector<std::string>& boards);

// Before anything runs: throws UsageError when the engine's programs are missing (parallel,
// sbatch) or, for Slurm, when a board has no licence of that name (`scontrol show licenses`).
void check_engine(EngineKind engine, const std::vector<std::string>& boards);
bool program_on_path(const std::string& name);

// 16 hex digits (FNV-1a) naming files and Slurm jobs of one batch or folder.
std::string stable_hash(const std::string& text);

// This executable, for the engines' command lines (/proc/self/exe).
std::filesystem::path self_exe();

}  // namespace slamperf::sweep
