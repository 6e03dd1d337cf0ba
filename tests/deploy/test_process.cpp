// The programs slamperf starts (ssh, rsync) end with it: a SIGKILLed `slamperf remote` must not
// leave an ssh session running the board's benchmark on.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "runner/deploy/process.h"
#include "tests/support/test_support.h"

namespace {

using Clock = std::chrono::steady_clock;

// Forks a stand-in for slamperf that starts `sleep 60` through `start`, which writes the
// program's pid (decimal) to the fd it is given; SIGKILLs the stand-in, and says whether the
// sleep ended within 5 s.
template <typename Start>
bool program_ends_with_its_killed_caller(Start start) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  pid_t caller = fork();
  if (caller == 0) {
    close(fds[0]);
    start(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  char text[32] = {};
  const ssize_t n = read(fds[0], text, sizeof text - 1);
  close(fds[0]);
  kill(caller, SIGKILL);
  waitpid(caller, nullptr, 0);
  const pid_t program = n > 0 ? static_cast<pid_t>(std::atoi(text)) : 0;
  if (program <= 0) return false;
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (!slamperf::test::process_ended(program) && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const bool ended = slamperf::test::process_ended(program);
  if (!ended) kill(program, SIGKILL);  // leave nothing behind, whatever the verdict
  return ended;
}

}  // namespace

TEST(DeployProcess, StreamedProgramEndsWithItsKilledCaller) {
  EXPECT_TRUE(program_ends_with_its_killed_caller([](int report) {
    bool reported = false;
    slamperf::deploy::run_process_streamed({"sleep", "60"}, [&](pid_t pid) {
      const std::string text = std::to_string(pid);
      if (!reported) reported = write(report, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    });
  }));
}

TEST(DeployProcess, CapturedProgramEndsWithItsKilledCaller) {
  // run_process has no tick: the program reports its own pid (sh's $$, kept by exec).
  EXPECT_TRUE(program_ends_with_its_killed_caller([](int report) {
    const std::string script = "printf '%s' $$ >&" + std::to_string(report) + "; exec sleep 60";
    slamperf::deploy::run_process({"sh", "-c", script});
  }));
}
