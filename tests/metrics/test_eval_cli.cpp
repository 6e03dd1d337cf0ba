// `slamperf eval` end to end: JSON on real data, the table, and every bad input as one line.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.h"

namespace {

using slamperf::test::run_slamperf;
using slamperf::test::shared_data;
using slamperf::test::TempDir;

std::string tum(const std::string& name) {
  return (shared_data() / "tum_trajectories" / name).string();
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// Exactly one line on stderr containing `expected`, non-zero exit, nothing on stdout.
void expect_one_line_error(const std::string& args, const std::string& expected, int code = 1) {
  const auto r = run_slamperf("eval " + args);
  EXPECT_EQ(r.exit_code, code) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(EvalCli, JsonOnFr1Xyz) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_trajectories");
  const auto r = run_slamperf("eval --json --ref " + tum("freiburg1_xyz-groundtruth.txt") +
                              " --est " + tum("freiburg1_xyz-rgbdslam.txt") + " --align sim3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["n"], 785);
  EXPECT_EQ(j["alignment"]["type"], "sim3");
  EXPECT_NEAR(j["alignment"]["scale"].get<double>(), 1.008001390, 5.01e-10);
  EXPECT_NEAR(j["ape"]["rmse"].get<double>(), 0.013389385, 5.01e-10);
  EXPECT_EQ(j["rpe"]["n"], 784);
  EXPECT_FALSE(j.contains("kitti"));
}

TEST(EvalCli, OptionOrderDoesNotMatterAndTableIsPrinted) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_trajectories");
  const auto a = run_slamperf("eval --est " + tum("freiburg1_xyz-rgbdslam.txt") + " --align none --ref " +
                              tum("freiburg1_xyz-groundtruth.txt"));
  const auto b = run_slamperf("eval --ref " + tum("freiburg1_xyz-groundtruth.txt") + " --align none --est " +
                              tum("freiburg1_xyz-rgbdslam.txt"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out.substr(a.out.find("matched")), b.out.substr(b.out.find("matched")));
  EXPECT_NE(a.out.find("APE [m]             785  0.020079418"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("RPE trans [m]       784  0.005764371"), std::string::npos) << a.out;
}

TEST(EvalCli, KittiSegmentsOnIndexedEstimate) {
  SLAMPERF_REQUIRE_SHARED_DATA("kitti_odom_poses");
  const auto base = shared_data() / "kitti_odom_poses";
  const auto r = run_slamperf("eval --json --kitti-segments --align none --ref " +
                              (base / "dataset/kitti_odom/gt_poses/10.txt").string() + " --est " +
                              (base / "result/example_0/10.txt").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["n"], 1197);
  EXPECT_GT(j["kitti"]["segments"].get<int>(), 0);
  EXPECT_GT(j["kitti"]["t_rel_percent"].get<double>(), 0.0);
  EXPECT_EQ(j["est_skipped"]["before_ref"], 0);
}

TEST(EvalCli, BadInputs) {
  TempDir dir;
  const std::string ok = (dir / "ok.txt").string();
  write(ok, "0.0 0 0 0 0 0 0 1\n0.1 1 0 0 0 0 0 1\n0.2 1 1 0 0 0 0 1\n0.3 0 1 1 0 0 0 1\n");
  write(dir / "seven.txt", "# header\n0.0 0 0 0 0 0 0 1\n0.1 1 0 0 0 0 1\n");
  write(dir / "nan.txt", "0.0 0 0 nan 0 0 0 1\n");
  write(dir / "zeroq.txt", "0.0 0 0 0 0 0 0 0\n");
  write(dir / "empty.txt", "# nothing here\n");
  write(dir / "late.txt", "100.0 0 0 0 0 0 0 1\n100.1 1 0 0 0 0 0 1\n");
  write(dir / "line.txt", "0.0 0 0 0 0 0 0 1\n0.1 1 0 0 0 0 0 1\n0.2 2 0 0 0 0 0 1\n");
  write(dir / "bad.kitti", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n");
  write(dir / "good.kitti", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 1\n");
  const std::string d = dir.path().string() + "/";

  expect_one_line_error("--ref " + ok + " --est " + d + "seven.txt",
                        d + "seven.txt:3: expected 8 fields 'timestamp tx ty tz qx qy qz qw', found 7");
  expect_one_line_error("--ref " + ok + " --est " + d + "nan.txt", d + "nan.txt:1: tz is nan (not finite)");
  expect_one_line_error("--ref " + ok + " --est " + d + "zeroq.txt", d + "zeroq.txt:1: quaternion has zero norm");
  expect_one_line_error("--ref " + ok + " --est " + d + "empty.txt",
                        d + "empty.txt: no trajectory data (file is empty or only comments)");
  expect_one_line_error("--ref " + ok + " --est " + d + "empty.txt --est-format tum",
                        "the estimated trajectory has no poses");
  expect_one_line_error("--ref " + ok + " --est " + d + "late.txt",
                        "no matching timestamps with max diff 0.01 s and offset 0 s");
  expect_one_line_error("--ref " + ok + " --est " + d + "late.txt --t-max-diff 0.02 --t-offset 5",
                        "no matching timestamps with max diff 0.02 s and offset 5 s");
  expect_one_line_error("--ref " + d + "line.txt --est " + d + "line.txt", "degenerate alignment");
  expect_one_line_error("--ref " + d + "bad.kitti --est " + ok + " --ref-format kitti",
                        d + "bad.kitti:2: expected 12 values like the first line, found 11");
  expect_one_line_error("--ref " + d + "missing.txt --est " + ok, d + "missing.txt: cannot open: no such file");
  expect_one_line_error("--ref " + ok + " --est " + ok + " --align sim2", "unknown alignment 'sim2'", 2);
  expect_one_line_error("--ref " + ok + " --est " + ok + " --ref-format xyz", "unknown trajectory format 'xyz'", 2);
  expect_one_line_error("--ref " + ok + " --est " + ok + " --rpe-unit s", "unknown RPE unit 's'", 2);
  expect_one_line_error("--ref " + ok + " --est " + ok + " --frobnicate", "unknown option '--frobnicate'", 2);
  expect_one_line_error("--ref " + ok + " --est " + ok + " --ref " + ok, "option '--ref' given more than once", 2);
  expect_one_line_error("--ref " + ok, "missing required option '--est'", 2);
  expect_one_line_error("--ref " + ok + " --est " + ok + " --t-max-diff abc", "t-max-diff", 2);
  expect_one_line_error("--ref " + ok + " --est " + ok + " --rpe-delta 0", "--rpe-delta must be > 0", 2);
  expect_one_line_error("--ref " + ok + " --est " + ok + " stray", "unexpected argument 'stray'", 2);
  expect_one_line_error("--ref " + ok + " --est " + d + "good.kitti",
                        "cannot associate a trajectory with frame indices");
}

TEST(EvalCli, HostileInputsGetMessagesThatSayWhatIsWrong) {
  const TempDir dir;
  const std::string d = dir.path().string() + "/";
  write(d + "ok.txt", "1.0 0 0 0 0 0 0 1\n2.0 1 0 0 0 0 0 1\n3.0 0 1 0 0 0 0 1\n4.0 1 1 1 0 0 0 1\n");
  std::filesystem::create_directory(d + "ref");
  expect_one_line_error("--ref " + d + "ref --est " + d + "ok.txt", d + "ref: is a directory, not a trajectory file");
  // Finite values whose spread overflows: not "collinear".
  write(d + "huge.txt", "1.0 0 0 0 0 0 0 1\n2.0 1e308 0 0 0 0 0 1\n3.0 0 -1e308 0 0 0 0 1\n4.0 1 1 1e308 0 0 0 1\n");
  expect_one_line_error("--ref " + d + "huge.txt --est " + d + "huge.txt", "positions are out of range");
}

TEST(EvalCli, NonMonotonicTimestampsAreWarnedAboutWithFileAndLine) {
  const TempDir dir;
  const std::string d = dir.path().string() + "/";
  write(d + "ok.txt", "1.0 0 0 0 0 0 0 1\n2.0 1 0 0 0 0 0 1\n3.0 0 1 0 0 0 0 1\n4.0 1 1 1 0 0 0 1\n");
  write(d + "back.txt", "1.0 0 0 0 0 0 0 1\n3.0 0 1 0 0 0 0 1\n2.0 1 0 0 0 0 0 1\n4.0 1 1 1 0 0 0 1\n");
  const auto r = run_slamperf("eval --align none --ref " + d + "ok.txt --est " + d + "back.txt");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "slamperf eval: warning: " + d +
                       "back.txt:3: timestamp 2000000000 ns is not after the previous one (line 2); the metrics "
                       "assume time order\n");
  EXPECT_EQ(run_slamperf("eval --align none --ref " + d + "ok.txt --est " + d + "ok.txt").err, "");
}

}  // namespace
