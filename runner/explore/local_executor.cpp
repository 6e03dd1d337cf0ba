#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>

#include "runner/common/error.h"
#include "runner/common/printable.h"
#include "runner/explore/trial_executor.h"
#include "runner/run/child_program.h"

namespace slamperf::explore {
namespace {

class LocalExecutor final : public TrialExecutor {
 public:
  explicit LocalExecutor(int jobs) : jobs_(jobs) {}

  void run(const std::vector<TrialJob>& batch, const std::function<void(const TrialDone&)>& done) override {
    std::map<pid_t, int64_t> running;
    size_t next = 0;
    while (next < batch.size() || !running.empty()) {
      while (next < batch.size() && static_cast<int>(running.size()) < jobs_) {
        running[start(batch[next])] = batch[next].trial;
        ++next;
      }
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0) {
        if (errno == EINTR) continue;
        throw UserError(std::string("explore: waiting for a trial failed: ") + std::strerror(errno));
      }
      auto it = running.find(pid);
      if (it == running.end()) continue;
      TrialDone d;
      d.trial = it->second;
      d.exit_code = run::exit_status(status);
      running.erase(it);
      done(d);
    }
  }

 private:
  // Each run in a process group of its own, so a terminal's Ctrl-C reaches explore only.
  static pid_t start(const TrialJob& job) {
    const int log = open(job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log < 0)
      throw UserError("cannot write '" + printable(job.log.string()) + "': " + std::strerror(errno));
    pid_t pid = -1;
    try {
      pid = run::start_child(job.argv, {.stdout_fd = log, .stderr_fd = log, .own_group = true});
    } catch (...) {
      close(log);
      throw;
    }
    close(log);
    return pid;
  }

  int jobs_;
};

}  // namespace

std::unique_ptr<TrialExecutor> make_local_executor(int jobs) { return std::make_unique<LocalExecutor>(jobs); }

}  // namespace slamperf::explore
