// `slamperf run` result files: frames.csv, <alias>.tum, summary.json, manifest.json.
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::test;

TEST(RunResults, NoopWritesEveryFile) {
  TempDir out;
  auto r = run_slamperf("run -i '" + rgbd_sequence().string() + "' -a test-noop -o '" + out.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << "quiet unless --log-frames: " << r.out;

  auto frames = read_frames(out / "frames.csv");
  const std::vector<std::string> expected_prefix = {"algorithm", "frame", "timestamp_ns", "begin_ns", "end_ns",
                                                    "duration_s", "cpu_s", "thread_cpu_s", "heap_bytes",
                                                    "heap_peak_bytes", "rss_bytes", "gpu_bytes", "status",
                                                    "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  EXPECT_EQ(frames.header, expected_prefix);
  ASSERT_EQ(frames.rows.size(), 12u);
  for (size_t i = 0; i < frames.rows.size(); ++i) {
    const auto& row = frames.rows[i];
    EXPECT_EQ(row[0], "test-noop");
    EXPECT_EQ(row[1], std::to_string(i));
    EXPECT_LE(std::stoll(row[3]), std::stoll(row[4]));
    EXPECT_NE(row[10], "") << "rss_bytes";
    EXPECT_EQ(row[12], "ok");
    EXPECT_EQ(row[19], "1") << "qw of the identity";
  }
  // Dataset timestamps at 30 Hz.
  EXPECT_NEAR(std::stoll(frames.rows[1][2]) - std::stoll(frames.rows[0][2]), 33333333, 2);

  std::string tum = read_file(out / "test-noop.tum");
  EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 12);
  EXPECT_TRUE(std::regex_search(tum, std::regex(R"(^0\.000000000 0 0 0 0 0 0 1\n)")));

  auto summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["schema_version"], 4);
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_TRUE(summary["error"].is_null());
  auto a = algorithm_block(summary, "test-noop");
  ASSERT_FALSE(a.is_null());
  EXPECT_EQ(a["status"], "ok");
  EXPECT_TRUE(a["error"].is_null());
  EXPECT_EQ(a["warnings"], nlohmann::json::array());
  EXPECT_EQ(a["frames"]["processed"], 12);
  EXPECT_EQ(a["frames"]["ok"], 12);
  EXPECT_EQ(a["sensor_set"], (std::vector<std::string>{"rgb", "depth"}));
  for (const char* k : {"mean", "median", "p95", "max", "min", "total"}) EXPECT_TRUE(a["frame_time_s"][k].is_number()) << k;
  EXPECT_GT(a["fps"].get<double>(), 0);
  EXPECT_GT(a["memory"]["rss_peak_bytes"].get<int64_t>(), 0);
  // The generated sequence has ground truth, but a constant estimate cannot be aligned.
  EXPECT_FALSE(a.contains("ate"));
  EXPECT_NE(a.value("accuracy_error", "").find("degenerate"), std::string::npos) << a.dump(1);
  EXPECT_TRUE(a["harness"]["outside_plugin_us_per_frame"].is_number());

  auto manifest = read_json(out / "manifest.json");
  EXPECT_EQ(manifest["hash"], "sha256");
  std::regex sha("^[0-9a-f]{64}$");
  EXPECT_TRUE(std::regex_match(manifest["dataset"]["sha256"].get<std::string>(), sha));
  EXPECT_EQ(manifest["dataset"]["size_bytes"], fs::file_size(rgbd_sequence()));
  ASSERT_EQ(manifest["algorithms"].size(), 1u);
  EXPECT_TRUE(std::regex_match(manifest["algorithms"][0]["sha256"].get<std::string>(), sha));
  EXPECT_EQ(manifest["algorithms"][0]["abi"], "1.2");
  EXPECT_EQ(manifest["command_line"][0], "slamperf");
  EXPECT_EQ(manifest["command_line"][1], "run");
  EXPECT_FALSE(manifest["slamperf"]["git_hash"].get<std::string>().empty());
  EXPECT_EQ(manifest["slamperf"]["features"]["heap_tracking"], true);
  EXPECT_FALSE(manifest["host"]["kernel"].get<std::string>().empty());
  EXPECT_TRUE(manifest["host"]["governors"].is_object());
  EXPECT_TRUE(manifest["finished_utc"].is_string());
}

TEST(RunResults, LogFramesPrintsOneLinePerFrame) {
  TempDir out;
  auto r = run_slamperf("run -i '" + rgbd_sequence().string() + "' -a test-noop --frames 4 --log-frames -o '" +
                        out.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("# test-noop"), std::string::npos);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2 + 4) << r.out;
}

const std::vector<std::string> kFrameColumns = {
    "algorithm", "frame", "timestamp_ns", "begin_ns", "end_ns", "duration_s", "cpu_s", "thread_cpu_s",
    "heap_bytes", "heap_peak_bytes", "rss_bytes", "gpu_bytes", "status", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};

TEST(RunResults, PhasesGoToTheAlgorithmsOwnFileAndFramesCsvKeepsItsColumns) {
  TempDir out;
  auto r = run_slamperf("run -i '" + rgbd_sequence().string() +
                        "' -a test-noop -a test-misbehave=m -p m.mode=fail -p m.at-frame=100 -o '" +
                        out.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto frames = read_frames(out / "frames.csv");
  EXPECT_EQ(frames.header, kFrameColumns);
  EXPECT_EQ(rows_of(frames, "test-noop"), 12u);
  EXPECT_EQ(rows_of(frames, "m"), 12u);
  EXPECT_FALSE(fs::exists(out / "test-noop.phases.csv")) << "test-noop declares no phase";
  const auto phases = read_frames(out / "m.phases.csv");
  EXPECT_EQ(phases.header, (std::vector<std::string>{"frame", "phase_work_s"}));
  ASSERT_EQ(phases.rows.size(), 12u);
  EXPECT_EQ(phases.rows.back()[0], frames.rows.back()[static_cast<size_t>(frames.column("frame"))]);
  EXPECT_GT(std::stod(phases.rows.back()[1]), 0);
  // The walking pose of test-misbehave: x = 0.1 k, y = 0.01 k^2.
  EXPECT_DOUBLE_EQ(std::stod(frames.rows.back()[static_cast<size_t>(frames.column("tx"))]), 1.1);
  EXPECT_DOUBLE_EQ(std::stod(frames.rows.back()[static_cast<size_t>(frames.column("ty"))]), 1.21);
  auto summary = read_json(out / "summary.json");
  auto m = algorithm_block(summary, "m");
  EXPECT_GT(m["phases"]["work"]["total_s"].get<double>(), 0);
  // Accuracy against the generated ground truth, computed after the run.
  ASSERT_TRUE(m.contains("ate")) << m.dump(1);
  EXPECT_EQ(m["ate"]["n"], 12);
  EXPECT_EQ(m["ate"]["alignment"]["type"], "se3");
  EXPECT_GT(m["ate"]["rmse"].get<double>(), 0);
  EXPECT_EQ(m["rpe"]["n"], 11);
  EXPECT_TRUE(m["slambench_mean_ate_m"].is_number());
}

TEST(RunResults, AnAlgorithmThatLosesMostFramesIsWarnedAbout) {
  TempDir out;
  // 9 of 12 frames lost: a warning. 5 of 12: no warning (not more than half).
  auto r = run_slamperf("run -i '" + rgbd_sequence().string() +
                        "' -a test-lost=gone -p gone.lost-from=3 -a test-lost=half -p half.lost-from=7 -o '" +
                        out.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["status"], "ok");
  auto gone = algorithm_block(summary, "gone");
  EXPECT_EQ(gone["status"], "ok");
  EXPECT_EQ(gone["frames"]["lost"], 9);
  ASSERT_EQ(gone["warnings"].size(), 1u) << gone.dump(1);
  EXPECT_EQ(gone["warnings"][0]["code"], "most_frames_lost");
  EXPECT_NE(gone["warnings"][0]["message"].get<std::string>().find("9 of 12 frames lost"), std::string::npos);
  EXPECT_EQ(algorithm_block(summary, "half")["warnings"], nlohmann::json::array());
  // The terminal table marks the row and says why.
  EXPECT_TRUE(std::regex_search(r.err, std::regex("\ngone +warning +3/9 "))) << r.err;
  EXPECT_NE(r.err.find("gone: warning: 9 of 12 frames lost"), std::string::npos) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("\nhalf +ok +7/5 "))) << r.err;
}

// frames.csv is created once with its final header and only appended to: a later algorithm
// that brings phases does not rewrite it (same inode, and what was on disk early stays the
// start of the file).
TEST(RunResults, FramesCsvIsWrittenOnceWhileALaterAlgorithmBringsPhases) {
  TempDir out;
  const fs::path dir = out / "res", early = out / "early.csv";
  const std::string csv = "'" + (dir / "frames.csv").string() + "'";
  // The run goes to the background (under the cross stage's emulator too); the shell polls.
  auto r = run_slamperf("run -i '" + rgbd_sequence().string() +
                        "' --realtime -a test-noop -a test-misbehave=m -p m.mode=fail -p m.at-frame=100 -o '" +
                        dir.string() + "' 2>/dev/null & p=$!; i=0; "
                        "while [ \"$(cat " + csv + " 2>/dev/null | wc -l)\" -lt 3 ] && [ $i -lt 2000 ]; do "
                        "sleep 0.005; i=$((i+1)); done; stat -c %i " + csv + "; cp " + csv + " '" + early.string() +
                        "'; wait $p; echo rc=$?; stat -c %i " + csv);
  std::istringstream lines(r.out);
  std::string inode_early, rc, inode_end;
  lines >> inode_early >> rc >> inode_end;
  ASSERT_EQ(rc, "rc=0") << r.out << r.err;
  EXPECT_EQ(inode_early, inode_end) << "frames.csv was replaced during the run";
  const std::string before = read_file(early), after = read_file(dir / "frames.csv");
  EXPECT_LT(before.size(), after.size()) << "the early copy was taken after the run";
  EXPECT_EQ(after.compare(0, before.size(), before), 0) << "frames.csv was rewritten, not appended to";
  // --realtime may drop a frame on a loaded machine: both algorithms have rows, none torn.
  const auto frames = read_frames(dir / "frames.csv");
  EXPECT_GT(rows_of(frames, "test-noop"), 0u);
  EXPECT_GT(rows_of(frames, "m"), 0u);
}
