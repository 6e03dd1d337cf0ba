// A plugin that crashes, hangs or fails must not take the others down; records measured
// before survive, also a kill -9 of the runner itself.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <sstream>
#include <fstream>
#include <thread>

#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::test;

namespace {

std::string run_args(const TempDir& out, const std::string& algos) {
  return "run -i '" + rgbd_sequence().string() + "' " + algos + " -o '" + out.path().string() + "'";
}

// Starts `slamperf <args>` in the background (its exit status lands in <ctl>/rc, its stderr in
// <ctl>/err: not in the result folder, which must be empty) and waits until its frames.csv has
// `rows` rows. Returns the runner's pid (0 on failure).
pid_t start_and_wait_for_rows(const TempDir& out, const TempDir& ctl, const std::string& args, size_t rows) {
  const fs::path pid_file = ctl / "pid";
  std::string cmd = "( '" + slamperf_exe().string() + "' " + args + " >/dev/null 2>'" + (ctl / "err").string() +
                    "' & echo $! > '" + pid_file.string() + "'; wait $!; echo $? > '" + (ctl / "rc").string() + "' ) &";
  if (std::system(cmd.c_str()) != 0) return 0;
  pid_t runner = 0;
  for (int i = 0; i < 200 && runner == 0; ++i) {
    std::ifstream(pid_file) >> runner;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return wait_for_rows(out.path(), rows) == rows ? runner : 0;
}

}  // namespace

TEST(RunIsolation, CrashIsRecordedAndTheNextAlgorithmRuns) {
  TempDir out;
  auto r = run_slamperf(run_args(out, "-a test-misbehave=crasher -p crasher.mode=crash -p crasher.at-frame=3 -a test-noop"));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("crasher: crashed"), std::string::npos) << r.err;
  auto summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["status"], "failed");
  auto c = algorithm_block(summary, "crasher");
  EXPECT_EQ(c["status"], "crashed");
  EXPECT_EQ(c["failure_frame"], 3);
  EXPECT_NE(c["error"].get<std::string>().find("signal 11"), std::string::npos) << c["error"];
  EXPECT_NE(c["error"].get<std::string>().find("process_once"), std::string::npos) << c["error"];
  EXPECT_EQ(c["frames"]["processed"], 3);
  EXPECT_EQ(algorithm_block(summary, "test-noop")["status"], "ok");
  auto frames = read_frames(out / "frames.csv");
  EXPECT_EQ(rows_of(frames, "crasher"), 3u);
  EXPECT_EQ(rows_of(frames, "test-noop"), 12u);
  std::string tum = read_file(out / "crasher.tum");
  EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 3);
}

TEST(RunIsolation, HangIsKilledAfterTheFrameTimeout) {
  TempDir out;
  auto t0 = std::chrono::steady_clock::now();
  auto r = run_slamperf(run_args(out, "-a test-misbehave=hanger -p hanger.mode=hang -p hanger.at-frame=2 -a test-noop --frame-timeout 0.5"));
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_LT(elapsed, 20);
  auto summary = read_json(out / "summary.json");
  auto h = algorithm_block(summary, "hanger");
  EXPECT_EQ(h["status"], "timeout");
  EXPECT_EQ(h["failure_frame"], 2);
  EXPECT_NE(h["error"].get<std::string>().find("--frame-timeout"), std::string::npos);
  EXPECT_EQ(h["frames"]["processed"], 2);
  EXPECT_EQ(algorithm_block(summary, "test-noop")["status"], "ok");
}

TEST(RunIsolation, FalseReturnIsAFailureWithTheFrameAndMessage) {
  TempDir out;
  auto r = run_slamperf(run_args(out, "-a test-misbehave=f -p f.mode=fail -p f.at-frame=4"));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  auto f = algorithm_block(read_json(out / "summary.json"), "f");
  EXPECT_EQ(f["status"], "failed");
  EXPECT_EQ(f["failure_frame"], 4);
  EXPECT_NE(f["error"].get<std::string>().find("deliberate failure at frame 4"), std::string::npos) << f["error"];
  EXPECT_EQ(f["frames"]["processed"], 5);
  EXPECT_EQ(f["frames"]["failed"], 1);
  auto frames = read_frames(out / "frames.csv");
  ASSERT_EQ(frames.rows.size(), 5u);
  EXPECT_EQ(frames.rows.back()[static_cast<size_t>(frames.column("status"))], "failed");
  EXPECT_EQ(f["log"][0]["level"], "error");
}

TEST(RunIsolation, KillNineKeepsEveryMeasuredRow) {
  TempDir out, ctl;
  // The plugin hangs at frame 6 and no timeout is set: the runner waits until we kill it.
  pid_t runner = start_and_wait_for_rows(out, ctl, run_args(out, "-a test-misbehave=h -p h.mode=hang -p h.at-frame=6 --frame-timeout 0"), 6);
  ASSERT_GT(runner, 0);
  std::string children = read_file("/proc/" + std::to_string(runner) + "/task/" + std::to_string(runner) + "/children");
  kill(runner, SIGKILL);
  for (std::istringstream in(children); in;) {
    pid_t child = 0;
    if (in >> child) kill(child, SIGKILL);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  auto frames = read_frames(out / "frames.csv");
  EXPECT_EQ(frames.rows.size(), 6u);
  EXPECT_EQ(frames.rows.back()[1], "5");
  std::string tum = read_file(out / "h.tum");
  EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 6);
}

TEST(RunIsolation, InterruptStopsTheRunAndCompletesTheResultFiles) {
  TempDir out, ctl;
  // The first algorithm hangs at frame 6 with no timeout; SIGINT (Ctrl-C, or `slamperf remote`
  // stopping a run on the board) must end the run with its 6 rows kept and the files complete.
  pid_t runner = start_and_wait_for_rows(
      out, ctl, run_args(out, "-a test-misbehave=h -p h.mode=hang -p h.at-frame=6 --frame-timeout 0 -a test-noop"), 6);
  ASSERT_GT(runner, 0);
  const fs::path rc_file = ctl / "rc";
  kill(runner, SIGINT);
  int rc = -1;
  for (int i = 0; i < 1000 && rc < 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::ifstream(rc_file) >> rc;
  }
  EXPECT_EQ(rc, 130) << read_file(ctl / "err");
  EXPECT_NE(read_file(ctl / "err").find("stopped by SIGINT"), std::string::npos) << read_file(ctl / "err");
  auto summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["status"], "interrupted");
  auto h = algorithm_block(summary, "h");
  EXPECT_EQ(h["status"], "interrupted");
  EXPECT_EQ(h["frames"]["processed"], 6);
  EXPECT_NE(h["error"].get<std::string>().find("SIGINT"), std::string::npos) << h["error"];
  auto noop = algorithm_block(summary, "test-noop");
  EXPECT_EQ(noop["status"], "interrupted");
  EXPECT_EQ(noop["frames"]["processed"], 0);
  EXPECT_FALSE(read_json(out / "manifest.json")["finished_utc"].is_null());
  EXPECT_EQ(read_frames(out / "frames.csv").rows.size(), 6u);
}
