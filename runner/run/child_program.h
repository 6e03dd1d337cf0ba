// A program the runner starts itself (ssh, rsync, GNU parallel, a trial's `slamperf run`): from
// an argv, never through a shell, its stdin from /dev/null (nothing may wait for a password or
// read our terminal), and ended by the kernel when we die, so a SIGKILLed slamperf leaves
// nothing running.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace slamperf::run {

struct ChildOutput {
  int stdout_fd = -1;  // replaces the child's stdout when >= 0
  int stderr_fd = -1;  // replaces the child's stderr when >= 0
  // A process group of its own: a terminal's Ctrl-C reaches only us, and we decide how to stop it.
  bool own_group = false;
};

// Starts argv[0] (looked up on PATH unless it has a '/'). A program that cannot be executed
// exits 127 after printing "<program>: <reason>" on its stderr. Throws UserError when fork fails.
pid_t start_child(const std::vector<std::string>& argv, const ChildOutput& output = {});

// The status the runner reports for a waitpid() status: the exit code, or 128 + the signal.
int exit_status(int wait_status);

// Waits for `pid` (through EINTR) and returns its exit_status().
int wait_child(pid_t pid);

}  // namespace slamperf::run
