// --engine slurm: every unfinished job becomes one `sbatch --wrap` job on an existing cluster,
// holding the Slurm licence named after its board (slurm.conf: Licenses=xu4-a:1,nano-1:1), so
// Slurm itself never runs two jobs of one board at once. Job names carry a hash of the batch
// file and the job's index: a resumed sweep finds its jobs still pending or running in
// squeue, waits for them instead of submitting them again, and submits only the rest. The
// jobs run wherever Slurm puts them and need this folder and the plan's datasets at the same
// paths (a shared file system), as any batch job does; sbatch exports our environment
// (SLAMPERF_SSH_CONFIG included) and honours SBATCH_PARTITION, SBATCH_ACCOUNT, ...
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "runner/common/error.h"
#include "runner/deploy/process.h"
#include "runner/deploy/remote_target.h"
#include "runner/sweep/job_engine.h"

namespace fs = std::filesystem;

namespace slamperf::sweep {
namespace {

std::string job_name_prefix(const JobBatch& batch) {
  return "slamperf-" + stable_hash((fs::absolute(batch.work_dir).lexically_normal() / batch.name).string()) + "-";
}

deploy::ProcessResult slurm_command(const std::vector<std::string>& argv) {
  deploy::ProcessResult r = deploy::run_process(argv);
  if (r.exit_code != 0)
    throw UserError(argv[0] + " failed (exit " + std::to_string(r.exit_code) + ": " + deploy::last_line(r.err) + ")");
  return r;
}

// Our jobs that Slurm still has (pending, running, completing), by name, with the reason
// squeue gives for a pending one.
std::map<std::string, std::string> queued_jobs(const std::string& prefix) {
  std::map<std::string, std::string> jobs;
  for (const std::string& line :
       deploy::split_lines(slurm_command({"squeue", "--noheader", "--me", "--format=%j|%T %r"}).out)) {
    const size_t bar = line.find('|');
    if (bar != std::string::npos && line.rfind(prefix, 0) == 0) jobs[line.substr(0, bar)] = line.substr(bar + 1);
  }
  return jobs;
}

// Each board's first job, then each board's second, ...: a FIFO scheduler (sched/builtin)
// stops at the first job whose licence is taken, so a board's queue must not block the others.
std::vector<size_t> round_robin(const JobBatch& batch, const std::vector<size_t>& pending) {
  std::map<std::string, size_t> seen;
  std::vector<std::pair<size_t, size_t>> order;  // (position on its board, index)
  for (size_t i : pending) order.emplace_back(seen[batch.jobs[i].board]++, i);
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<size_t> out;
  for (const auto& [position, index] : order) out.push_back(index);
  return out;
}

}  // namespace

void check_slurm(const std::vector<std::string>& boards) {
  for (const char* program : {"sbatch", "squeue", "scontrol"})
    if (!program_on_path(program))
      throw UsageError(std::string("--engine slurm: ") + program + " is not installed (apt-get install slurm-client)");
  deploy::ProcessResult r = deploy::run_process({"scontrol", "--oneliner", "show", "licenses"});
  if (r.exit_code != 0)
    throw UsageError("--engine slurm: cannot reach the Slurm controller (scontrol: " + deploy::last_line(r.err) + ")");
  std::set<std::string> licences;
  for (const std::string& line : deploy::split_lines(r.out)) {
    const size_t at = line.find("LicenseName=");
    if (at == std::string::npos) continue;
    const size_t begin = at + 12;
    licences.insert(line.substr(begin, line.find(' ', begin) - begin));
  }
  for (const std::string& board : boards)
    if (!licences.count(board))
      throw UsageError("--engine slurm: board " + board + " has no Slurm licence of its name (add Licenses=" + board +
                       ":1 to slurm.conf, then `scontrol reconfigure`)");
}

void run_slurm(const JobBatch& batch, const std::vector<size_t>& pending) {
  const std::string prefix = job_name_prefix(batch);
  const std::map<std::string, std::string> already = queued_jobs(prefix);
  const std::string exe = self_exe().string(), file = batch_file(batch).string();
  for (size_t i : round_robin(batch, pending)) {
    const std::string name = prefix + std::to_string(i);
    if (already.count(name)) continue;  // submitted by the interrupted sweep: wait for it
    slurm_command({"sbatch", "--parsable", "--job-name=" + name, "--licenses=" + batch.jobs[i].board,
                   "--ntasks=1", "--output=" + (fs::absolute(batch.work_dir) / "logs" / ("slurm-" + std::to_string(i) + ".out")).string(),
                   "--chdir=" + fs::current_path().string(),
                   "--wrap=exec " + deploy::shell_join({exe, "sweep", "--exec-job", fs::absolute(file).string(), "--job",
                                                        std::to_string(i)})});
  }
  std::fprintf(stderr, "slamperf sweep: %zu jobs in Slurm (squeue --me --name %s<n>)\n", pending.size(), prefix.c_str());
  std::set<std::string> warned;
  for (auto queued = queued_jobs(prefix); !queued.empty(); queued = queued_jobs(prefix)) {
    for (const auto& [name, state] : queued)  // a held job waits for a person, not for a board
      if (state.find("held") != std::string::npos && warned.insert(name).second)
        std::fprintf(stderr, "slamperf sweep: Slurm holds %s (%s): `scontrol release` or `scancel` it\n", name.c_str(),
                     state.c_str());
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

}  // namespace slamperf::sweep
