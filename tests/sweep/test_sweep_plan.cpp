// The sweep plan: what a valid plan expands into, and one clear PLAN:line error per mistake.
#include <gtest/gtest.h>

#include <fstream>

#include "runner/common/error.h"
#include "runner/sweep/sweep_jobs.h"
#include "runner/sweep/sweep_plan.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using slamperf::sweep::parse_plan_text;

namespace {

class SweepPlan : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(tmp_ / "room.spseq") << "x"; }
  std::string error_of(const std::string& yaml) {
    try {
      parse_plan_text(yaml, tmp_ / "plan.yaml");
    } catch (const slamperf::UsageError& e) {
      return e.what();
    }
    return "(accepted)";
  }
  slamperf::test::TempDir tmp_;
};

const char* kGood =
    "datasets: [room.spseq]\n"
    "algorithms:\n"
    "  - {alias: kf-fast, plugin: kfusion-cpp, params: {compute-size-ratio: 4, volume-resolution: 128}}\n"
    "  - {alias: orb, plugin: sparse-orb}\n"
    "boards:\n"
    "  - {name: xu4-a, profile: odroid-xu4, host: odroid@10.0.0.7, dest: slamperf}\n"
    "  - {name: here, profile: linux-host, host: local}\n"
    "repeats: 3\n"
    "run_options: [--power]\n";

}  // namespace

TEST_F(SweepPlan, ExpandsBoardsDatasetsAlgorithmsAndRepeatsIntoRuns) {
  auto plan = parse_plan_text(kGood, tmp_ / "plan.yaml");
  ASSERT_EQ(plan.datasets.size(), 1u);
  EXPECT_EQ(plan.datasets[0].name, "room");
  EXPECT_EQ(plan.datasets[0].path, tmp_ / "room.spseq");  // relative to the plan's folder
  ASSERT_EQ(plan.algorithms.size(), 2u);
  EXPECT_EQ(plan.algorithms[0].params.size(), 2u);
  auto batch = slamperf::sweep::expand_jobs(plan, tmp_ / "out");
  ASSERT_EQ(batch.jobs.size(), 2u * 1u * 2u * 3u);
  EXPECT_EQ(batch.boards, (std::vector<std::string>{"xu4-a", "here"}));
  const auto& remote = batch.jobs[0];
  EXPECT_EQ(remote.id, "xu4-a/room/kf-fast/1");
  EXPECT_EQ(remote.result_dir, tmp_ / "out" / "xu4-a" / "room" / "kf-fast" / "1");
  const std::vector<std::string> head{"remote", "--host", "odroid@10.0.0.7", "--dest", "slamperf", "--", "run", "-i"};
  EXPECT_EQ(std::vector<std::string>(remote.argv.begin(), remote.argv.begin() + 8), head);
  auto has = [](const std::vector<std::string>& v, const std::string& w) { return std::find(v.begin(), v.end(), w) != v.end(); };
  EXPECT_TRUE(has(remote.argv, "kf-fast.compute-size-ratio=4"));
  EXPECT_TRUE(has(remote.argv, "kfusion-cpp=kf-fast"));
  EXPECT_TRUE(has(remote.argv, "odroid-xu4"));  // --board: the run uses the plan's profile
  EXPECT_TRUE(has(remote.argv, "--power"));
  const auto& local = batch.jobs.back();
  EXPECT_EQ(local.id, "here/room/orb/3");
  EXPECT_EQ(local.argv.front(), "run");
  EXPECT_EQ(local.argv.back(), (tmp_ / "out" / "here" / "room" / "orb" / "3").string());
}

TEST_F(SweepPlan, EachMistakeIsOneLineNamingTheFileLineAndKey) {
  const std::string f = (tmp_ / "plan.yaml").string();
  EXPECT_EQ(error_of("datasets: [room.spseq\nalgorithms: x\n").rfind(f + ":", 0), 0u);
  EXPECT_NE(error_of("datasets: [room.spseq\nalgorithms: x\n").find("malformed YAML"), std::string::npos);
  std::string bad = kGood;
  bad.replace(bad.find("repeats: 3"), 10, "repeat: 3");
  EXPECT_EQ(error_of(bad), f + ":8: unknown key 'repeat' in the plan (known: algorithms, boards, datasets, repeats, run_options)");
  bad = kGood;
  bad.replace(bad.find("repeats: 3"), 10, "repeats: 0");
  EXPECT_EQ(error_of(bad), f + ":8: repeats must be >= 1 (got 0)");
  bad = kGood;
  bad.replace(bad.find("[room.spseq]"), 12, "[room.spseq, missing.spseq]");
  EXPECT_NE(error_of(bad).find(f + ":1: dataset 'missing.spseq' does not exist"), std::string::npos) << error_of(bad);
  bad = kGood;
  bad.replace(bad.find("alias: orb"), 10, "alias: kf-fast");
  EXPECT_EQ(error_of(bad), f + ":4: two algorithms have the alias 'kf-fast'");
  bad = kGood;
  bad.replace(bad.find("dest: slamperf"), 14, "dset: slamperf");
  EXPECT_NE(error_of(bad).find(f + ":6: unknown key 'dset' in a board"), std::string::npos) << error_of(bad);
  bad = kGood;
  bad.replace(bad.find("host: local"), 11, "host: a@b:notaport");
  EXPECT_NE(error_of(bad).find(f + ":7: board here: "), std::string::npos) << error_of(bad);
  bad = kGood;
  bad.replace(bad.find("profile: linux-host, "), 21, "");
  EXPECT_EQ(error_of(bad), f + ":7: board here has no 'profile'");
  bad = kGood;
  bad.replace(bad.find("[--power]"), 9, "[--power, -o, x]");
  EXPECT_NE(error_of(bad).find(f + ":9: run_options: -o is set by the sweep itself"), std::string::npos) << error_of(bad);
  EXPECT_NE(error_of("datasets: []\nalgorithms: []\nboards: []\n").find(":1: 'datasets' must be a non-empty list"),
            std::string::npos);
}

// explore --boards: the boards of a plan (its other keys ignored) or of a file with only them,
// checked as in a plan.
TEST_F(SweepPlan, ABoardsFileIsReadLikeThePlansBoards) {
  const fs::path file = tmp_ / "boards.yaml";
  auto boards = slamperf::sweep::parse_boards_text(kGood, file);
  ASSERT_EQ(boards.size(), 2u);
  EXPECT_EQ(boards[0].name, "xu4-a");
  EXPECT_EQ(boards[0].host, "odroid@10.0.0.7");
  EXPECT_EQ(boards[1].profile, "linux-host");
  EXPECT_TRUE(boards[1].local());
  boards = slamperf::sweep::parse_boards_text("boards:\n  - {name: a, profile: linux-host, host: local}\n", file);
  ASSERT_EQ(boards.size(), 1u);
  EXPECT_EQ(boards[0].line, 2);
  const auto error_of_boards = [&](const std::string& yaml) -> std::string {
    try {
      slamperf::sweep::parse_boards_text(yaml, file);
    } catch (const slamperf::UsageError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  EXPECT_EQ(error_of_boards("datasets: [x]\n"), file.string() + ":1: 'boards' must be a non-empty list of {name, profile, host[, dest, identity]}");
  EXPECT_EQ(error_of_boards("- a\n"), file.string() + ":1: the boards file must be a mapping with a 'boards' list");
  EXPECT_EQ(error_of_boards("boards:\n  - {name: a, profile: p, host: local}\n  - {name: a, profile: p, host: local}\n"),
            file.string() + ":3: two boards are named 'a'");
  EXPECT_EQ(error_of_boards("boards: [{name: a, host: local}]\n"), file.string() + ":1: board a has no 'profile'");
}
