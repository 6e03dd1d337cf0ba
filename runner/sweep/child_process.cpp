#include "runner/sweep/child_process.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "runner/common/error.h"
#include "runner/run/child_program.h"

namespace slamperf::sweep {

int run_child(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  int log_fd = -1;
  if (!log.empty()) {
    log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd < 0) throw UserError("cannot write " + log.string() + ": " + std::strerror(errno));
  }
  pid_t pid = -1;
  try {
    pid = run::start_child(argv, {.stdout_fd = log_fd, .stderr_fd = log_fd});
  } catch (...) {
    if (log_fd >= 0) close(log_fd);
    throw;
  }
  if (log_fd >= 0) close(log_fd);
  return run::wait_child(pid);
}

}  // namespace slamperf::sweep
