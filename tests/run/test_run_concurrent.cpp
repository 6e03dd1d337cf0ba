// Concurrent phases (ABI 1.2): work that starts in a frame's process_once and ends on the
// plugin's own thread lands in <alias>.concurrent.csv keyed by that frame and in the phase
// totals of summary.json, marked concurrent; misuse is counted, unfinished work reported.
#include <filesystem>
#include <set>
#include <string>

#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::test;

namespace {

double sum_seconds(const FrameTable& t) {
  double s = 0;
  for (const auto& row : t.rows) s += std::stod(row[2]);
  return s;
}

}  // namespace

TEST(RunConcurrent, WorkEndedOnThePluginsThreadIsAPhaseOfTheFrameItStartedOn) {
  TempDir out;
  auto r = run_on(rgbd_sequence(), out, "-a test-concurrent=c -p c.sleep-ms=5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto work = read_frames(out / "c.concurrent.csv");
  EXPECT_EQ(work.header, (std::vector<std::string>{"frame", "phase", "seconds"}));
  ASSERT_EQ(work.rows.size(), 4u) << "every 3rd of 12 frames";
  std::multiset<std::string> frames;
  for (const auto& row : work.rows) {
    frames.insert(row[0]);
    EXPECT_EQ(row[1], "mapping");
    EXPECT_GE(std::stod(row[2]), 0.005) << "ended after the thread's sleep";
  }
  EXPECT_EQ(frames, (std::multiset<std::string>{"0", "3", "6", "9"}));

  const auto a = algorithm_block(read_json(out / "summary.json"), "c");
  EXPECT_EQ(a["phases"]["mapping"]["concurrent"], true);
  EXPECT_EQ(a["phases"]["track"]["concurrent"], false);
  EXPECT_FALSE(a["phases"]["track"].contains("concurrent_s"));
  EXPECT_NEAR(a["phases"]["mapping"]["total_s"].get<double>(), sum_seconds(work), 1e-6);
  EXPECT_NEAR(a["phases"]["mapping"]["concurrent_s"].get<double>(), sum_seconds(work), 1e-6);
  EXPECT_NEAR(a["phases"]["mapping"]["mean_s"].get<double>(), sum_seconds(work) / 12, 1e-6);
  EXPECT_EQ(a["concurrent_unfinished"], 0);
  EXPECT_EQ(a["warnings"], nlohmann::json::array());
  EXPECT_EQ(a["log"], nlohmann::json::array()) << "no misuse";
  // The collection after each frame allocates nothing.
  const auto& steady = a["harness"]["runner_allocations_steady_state"];
  if (!steady.is_null()) {
    EXPECT_EQ(steady, 0);
  }

  // The per-frame phases file is unchanged: the concurrent work is not in its rows.
  const auto phases = read_frames(out / "c.phases.csv");
  ASSERT_EQ(phases.rows.size(), 12u);
  for (const auto& row : phases.rows) EXPECT_EQ(std::stod(row[static_cast<size_t>(phases.column("phase_mapping_s"))]), 0);
}

TEST(RunConcurrent, WorkCountedFromItsStartOnThePluginsThread) {
  TempDir out;
  auto r = run_on(rgbd_sequence(), out, "-a test-concurrent=s -p s.start=true -p s.sleep-ms=5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto work = read_frames(out / "s.concurrent.csv");
  ASSERT_EQ(work.rows.size(), 4u);
  for (const auto& row : work.rows) EXPECT_GE(std::stod(row[2]), 0.005);
  const auto a = algorithm_block(read_json(out / "summary.json"), "s");
  EXPECT_EQ(a["log"], nlohmann::json::array()) << "start() is no misuse";
  EXPECT_NEAR(a["phases"]["mapping"]["total_s"].get<double>(), sum_seconds(work), 1e-6);
}

TEST(RunConcurrent, AnAlgorithmWithoutConcurrentPhasesGetsNoFile) {
  TempDir out;
  auto r = run_on(rgbd_sequence(), out, "-a test-misbehave=m -p m.mode=fail -p m.at-frame=100");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "m.concurrent.csv"));
  const auto a = algorithm_block(read_json(out / "summary.json"), "m");
  EXPECT_EQ(a["phases"]["work"]["concurrent"], false);
  EXPECT_EQ(a["concurrent_unfinished"], 0);
}

TEST(RunConcurrent, WorkNeverEndedIsCountedUnfinished) {
  TempDir out;
  auto r = run_on(rgbd_sequence(), out, "-a test-concurrent=l -p l.mode=leak");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "l.concurrent.csv"));
  const auto a = algorithm_block(read_json(out / "summary.json"), "l");
  EXPECT_EQ(a["concurrent_unfinished"], 4);
  EXPECT_EQ(a["phases"]["mapping"]["concurrent"], true) << "begun concurrently, though never ended";
  ASSERT_EQ(a["warnings"].size(), 1u) << a["warnings"].dump();
  EXPECT_EQ(a["warnings"][0]["code"], "concurrent_unfinished");
}

TEST(RunConcurrent, MisuseIsCountedNotFatal) {
  TempDir out;
  // Frame 0: 3 bad ends, 5 begins that find the table full (its 256 slots hold work ended
  // but not yet collected), 1 unknown phase, and the frame's own job finds it full too.
  auto r = run_on(rgbd_sequence(), out, "-a test-concurrent=m -p m.mode=misuse -p m.every=100");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto work = read_frames(out / "m.concurrent.csv");
  EXPECT_EQ(work.rows.size(), 256u);
  for (const auto& row : work.rows) EXPECT_EQ(row[0], "0");
  const auto a = algorithm_block(read_json(out / "summary.json"), "m");
  EXPECT_EQ(a["status"], "ok");
  EXPECT_EQ(a["concurrent_unfinished"], 0);
  std::set<std::string> messages;
  for (const auto& l : a["log"]) messages.insert(l["message"].get<std::string>());
  EXPECT_TRUE(messages.count("concurrent_phase_begin: too many open tickets")) << a["log"].dump(1);
  EXPECT_TRUE(messages.count("concurrent_phase_end/start: 3 call(s) with an unknown or already ended ticket")) << a["log"].dump(1);
  EXPECT_TRUE(messages.count("10 host API misuse(s)")) << a["log"].dump(1);
}

TEST(RunConcurrent, WorkEndedBeforeACrashIsKept) {
  TempDir out;
  // wait=true: each process_once waits for the earlier work, so the work of frames 0 and 3
  // is collected after frames 1 and 4; that of frame 6 ends in frame 7, which crashes.
  auto r = run_on(rgbd_sequence(), out,
                  "-a test-concurrent=x -p x.mode=crash -p x.crash-at=7 -p x.wait=true -p x.sleep-ms=1");
  ASSERT_EQ(r.exit_code, 3) << r.err;
  const auto work = read_frames(out / "x.concurrent.csv");
  ASSERT_EQ(work.rows.size(), 2u);
  EXPECT_EQ(work.rows[0][0], "0");
  EXPECT_EQ(work.rows[1][0], "3");
  const auto a = algorithm_block(read_json(out / "summary.json"), "x");
  EXPECT_EQ(a["status"], "crashed");
  EXPECT_EQ(a["phases"]["mapping"]["concurrent"], true);
  EXPECT_NEAR(a["phases"]["mapping"]["total_s"].get<double>(), sum_seconds(work), 1e-6);
  EXPECT_TRUE(a["concurrent_unfinished"].is_null()) << "unknown after a crash";
}

TEST(RunConcurrent, APluginOfAbi11StillRuns) {
  TempDir out;
  auto r = run_on(rgbd_sequence(), out, "-a test-abi-1-1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_json(out / "manifest.json")["algorithms"][0]["abi"], "1.1");
  const auto a = algorithm_block(read_json(out / "summary.json"), "test-abi-1-1");
  EXPECT_EQ(a["frames"]["processed"], 12);
  EXPECT_EQ(a["phases"]["work"]["concurrent"], false);
  EXPECT_EQ(a["log"], nlohmann::json::array());
}
