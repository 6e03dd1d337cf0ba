// --engine parallel: GNU parallel runs the batch. Its sshlogins are the boards ("@board/1/board":
// one slot each, `--hostgroups` pins every job to its board with an "N@board" argument), and its
// --ssh is a local shell: the job itself then reaches the board through `slamperf remote` (or
// runs here for `host: local`), which copies datasets into the board's cache and pulls the
// results with the ssh settings of deploy and remote. `--joblog` records every job that ended;
// a re-run of the same batch passes `--resume-failed`, so parallel skips the jobs that succeeded.
#include <fstream>

#include "runner/common/error.h"
#include "runner/deploy/remote_target.h"
#include "runner/sweep/child_process.h"
#include "runner/sweep/job_engine.h"

namespace fs = std::filesystem;

namespace slamperf::sweep {
namespace {

// A joblog belongs to one batch (explore runs several in one folder).
std::string batch_key(const JobBatch& batch) {
  std::string ids;
  for (const Job& job : batch.jobs) ids += job.id + '\n';
  return stable_hash(ids);
}

void write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw UserError("cannot write " + file.string());
}

}  // namespace

void run_parallel(const JobBatch& batch, const std::vector<size_t>& pending) {
  (void)pending;  // parallel is given the whole batch: its joblog's sequence numbers stay stable
  const fs::path dir = batch.work_dir;
  std::string logins;
  for (const std::string& board : batch.boards) logins += "@" + board + "/1/" + board + "\n";
  write_file(dir / "sshlogins", logins);
  const fs::path shell = dir / "board-shell";
  write_file(shell,
             "#!/bin/sh\n"
             "# GNU parallel's --ssh for a sweep: runs the job on this machine (the job reaches its board).\n"
             "shift\n"
             "[ \"$1\" = \"--\" ] && shift\n"
             "exec /bin/sh -c \"$*\"\n");
  fs::permissions(shell, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec, fs::perm_options::replace);
  std::string args;
  for (size_t i = 0; i < batch.jobs.size(); ++i) args += std::to_string(i) + "@" + batch.jobs[i].board + "\n";
  const fs::path input = dir / ("parallel-" + batch_key(batch) + ".jobs");
  const fs::path joblog = dir / ("parallel-" + batch_key(batch) + ".joblog");
  write_file(input, args);
  const bool resume = fs::exists(joblog);
  // parallel splits --ssh into words: the shell's path is quoted. It runs each job with the
  // caller's $SHELL, which may be nologin or unset (a CI runner, a service): /bin/sh is pinned.
  std::vector<std::string> argv{"env", "PARALLEL_SHELL=/bin/sh", "parallel", "--will-cite", "--sshloginfile", (dir / "sshlogins").string(),
                                "--ssh", deploy::shell_quote(shell.string()), "--hostgroups", "-j1", "--joblog", joblog.string()};
  if (resume) argv.push_back("--resume-failed");
  argv.push_back(deploy::shell_join({self_exe().string(), "sweep", "--exec-job", batch_file(batch).string(), "--job"}) + " {}");
  argv.insert(argv.end(), {"::::", input.string()});
  // parallel's exit status counts the failed jobs; run_batch reports what is unfinished.
  run_child(argv);
}

}  // namespace slamperf::sweep
