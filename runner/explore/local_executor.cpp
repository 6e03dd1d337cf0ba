#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>

#include "runner/common/error.h"
#include "runner/common/printable.h"
#include "runner/explore/trial_executor.h"
#include "runner/run/parent_death.h"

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
      d.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      running.erase(it);
      done(d);
    }
  }

 private:
  static pid_t start(const TrialJob& job) {
    const int log = open(job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log < 0)
      throw UserError("cannot write '" + printable(job.log.string()) + "': " + std::strerror(errno));
    std::vector<char*> argv;
    for (const auto& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) {
      close(log);
      throw UserError(std::string("explore: cannot start a trial: ") + std::strerror(errno));
    }
    if (pid == 0) {
      run::end_with_parent(parent);
      setpgid(0, 0);
      const int null_in = open("/dev/null", O_RDONLY);
      if (null_in >= 0) dup2(null_in, STDIN_FILENO);
      dup2(log, STDOUT_FILENO);
      dup2(log, STDERR_FILENO);
      execv(argv[0], argv.data());
      const char* why = std::strerror(errno);
      (void)!write(STDERR_FILENO, "cannot start slamperf run: ", 27);
      (void)!write(STDERR_FILENO, why, std::strlen(why));
      _exit(127);
    }
    close(log);
    return pid;
  }

  int jobs_;
};

}  // namespace

std::unique_ptr<TrialExecutor> make_local_executor(int jobs) { return std::make_unique<LocalExecutor>(jobs); }

}  // namespace slamperf::explore
