// Signals from outside: the algorithm's process dies with a SIGKILLed runner, and a terminal's
// Ctrl-C (SIGINT to the whole process group) records the running algorithm as interrupted.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <sstream>
#include <thread>
#include <vector>

#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

using namespace slamperf::test;
using Clock = std::chrono::steady_clock;

namespace {

// The first algorithm hangs at frame 6 with no timeout: only a signal ends it.
std::vector<std::string> hanging_run(const TempDir& out) {
  return {"run", "-i", rgbd_sequence().string(), "-a", "test-misbehave=h", "-p", "h.mode=hang",
          "-p", "h.at-frame=6", "--frame-timeout", "0", "-a", "test-noop", "-o", out.path().string()};
}

// Starts `slamperf <args>` as the leader of its own process group, as a shell starts a
// foreground job, with stderr in `err` (outside `out`, which the run wants empty); waits for
// `rows` rows in frames.csv. Returns the
// runner's pid (also its group id), or 0 when the rows did not come.
pid_t start_group(const TempDir& out, const std::filesystem::path& err_file, const std::vector<std::string>& args,
                  size_t rows) {
  const std::string exe = slamperf_exe().string(), err = err_file.string();
  std::vector<char*> argv{const_cast<char*>(exe.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int null = open("/dev/null", O_WRONLY);
    if (fd >= 0) dup2(fd, STDERR_FILENO);
    if (null >= 0) dup2(null, STDOUT_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  if (pid < 0) return 0;
  setpgid(pid, pid);  // also here: the group exists before either side goes on
  if (wait_for_rows(out.path(), rows) == rows) return pid;
  kill(-pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return 0;
}

// The algorithm's process: the runner's one child while an algorithm runs (0 if not exactly one).
pid_t algorithm_process_of(pid_t runner) {
  std::vector<pid_t> children;
  std::istringstream in(read_file("/proc/" + std::to_string(runner) + "/task/" + std::to_string(runner) + "/children"));
  for (pid_t child; in >> child;) children.push_back(child);
  return children.size() == 1 ? children.front() : 0;
}

// The runner's exit status, waiting up to 20 s (then it is killed and -1 returned).
int exit_status_of(pid_t runner) {
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  int status = 0;
  while (waitpid(runner, &status, WNOHANG) == 0) {
    if (Clock::now() > deadline) {
      kill(-runner, SIGKILL);
      waitpid(runner, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void expect_interrupted_by_sigint(const TempDir& out, const std::filesystem::path& err, int rc) {
  EXPECT_EQ(rc, 130) << read_file(err);
  auto summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["status"], "interrupted");
  auto h = algorithm_block(summary, "h");
  EXPECT_EQ(h["status"], "interrupted") << h["error"];
  EXPECT_NE(h["error"].get<std::string>().find("SIGINT"), std::string::npos) << h["error"];
  EXPECT_EQ(h["frames"]["processed"], 6);
  EXPECT_EQ(algorithm_block(summary, "test-noop")["status"], "interrupted");
  EXPECT_EQ(read_frames(out / "frames.csv").rows.size(), 6u);
}

// Each test starts a run whose first algorithm hangs at frame 6, then signals it.
class RunSignals : public ::testing::Test {
 protected:
  void SetUp() override {
    runner = start_group(out, ctl / "err", hanging_run(out), 6);
    ASSERT_GT(runner, 0) << read_file(ctl / "err");
    child = algorithm_process_of(runner);
    ASSERT_GT(child, 0);
  }
  // Whatever a test left running in the group (nothing when it passed) goes.
  void TearDown() override {
    if (runner <= 0) return;
    kill(-runner, SIGKILL);
    waitpid(runner, nullptr, 0);
  }
  TempDir out;
  TempDir ctl;  // the runner's stderr
  pid_t runner = 0;
  pid_t child = 0;  // the algorithm's process
};

}  // namespace

TEST_F(RunSignals, AlgorithmProcessEndsWithAKilledRunner) {
  kill(runner, SIGKILL);
  waitpid(runner, nullptr, 0);
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (!process_ended(child) && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(process_ended(child)) << "the algorithm's process " << child << " outlived its SIGKILLed runner";
}

TEST_F(RunSignals, CtrlCToTheProcessGroupRecordsInterrupted) {
  kill(-runner, SIGINT);  // what a terminal's Ctrl-C does: the runner and its child at once
  expect_interrupted_by_sigint(out, ctl / "err", exit_status_of(runner));
}

TEST_F(RunSignals, CtrlCReachingTheAlgorithmBeforeTheRunnerRecordsInterrupted) {
  // The kernel signals a group's members in some order; the worst case for the runner is the
  // child handling its SIGINT well before the runner does.
  kill(child, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  kill(-runner, SIGINT);
  expect_interrupted_by_sigint(out, ctl / "err", exit_status_of(runner));
}
