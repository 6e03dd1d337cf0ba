#include "runner/run/child_program.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "runner/common/error.h"
#include "runner/run/parent_death.h"

namespace slamperf::run {

pid_t start_child(const std::vector<std::string>& argv, const ChildOutput& output) {
  SLAMPERF_CHECK(!argv.empty());
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw UserError(std::string("cannot start ") + argv[0] + ": " + std::strerror(errno));
  if (pid == 0) {
    end_with_parent(parent);
    if (output.own_group) setpgid(0, 0);
    if (output.stdout_fd >= 0) dup2(output.stdout_fd, STDOUT_FILENO);
    if (output.stderr_fd >= 0) dup2(output.stderr_fd, STDERR_FILENO);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    execvp(args[0], args.data());
    dprintf(STDERR_FILENO, "%s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  if (output.own_group) setpgid(pid, pid);  // also here: no race with a Ctrl-C right after fork
  return pid;
}

int exit_status(int wait_status) {
  return WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
}

int wait_child(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return exit_status(status);
}

}  // namespace slamperf::run
