// Runs a local program (ssh, rsync) from an argv vector — never through a shell — and captures
// what it printed, so a failure can be turned into one clear line.
#pragma once
#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace slamperf::deploy {

struct ProcessResult {
  int exit_code = -1;    // 128 + signal when killed; 127 when the program is missing
  std::string out;
  std::string err;
};

// stdout is captured unless pass_stdout (then it goes to our stdout, e.g. streamed progress).
ProcessResult run_process(const std::vector<std::string>& argv, bool pass_stdout = false);

// Runs argv with our stdout and stderr (live output, e.g. a remote run's progress) in a process
// group of its own, so a terminal's Ctrl-C reaches only us and we decide how to stop it.
// `tick` is called about every 50 ms while it runs. Returns the exit code as above.
int run_process_streamed(const std::vector<std::string>& argv, const std::function<void(pid_t)>& tick);

// The non-empty lines of a program's output, without their line ends.
std::vector<std::string> split_lines(const std::string& text);

// The last non-empty line of a program's stderr (ssh/rsync put the reason there).
std::string last_line(const std::string& text);

}  // namespace slamperf::deploy
