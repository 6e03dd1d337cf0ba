// End-to-end tests of `slamperf explore` with the test-tradeoff plugin: trials.csv, front.json,
// infeasible trials, constraints, mixed spaces, determinism, resume after SIGKILL, bad input.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <cmath>
#include <set>
#include <thread>

#include "tests/explore/explore_test_data.h"

namespace fs = std::filesystem;
using namespace slamperf::test;

namespace {

const std::string kMixed =
    "--space work=20:2000 --space scale=0.01:100:log --space 'mode=plain|precise|fast' --space pyramid=1:4 ";

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read_file(p)); }

std::vector<std::string> column(const std::vector<std::vector<std::string>>& t, const std::string& name) {
  std::vector<std::string> out;
  for (size_t r = 1; r < t.size(); ++r) out.push_back(field(t, r, name));
  return out;
}

TEST(ExploreCli, TrialsCsvHasTheColumnsAndOneRowPerTrial) {
  TempDir dir;
  auto r = explore(dir / "c", kMixed + "--objectives fps,ate,heap --budget 5 --optimizer random");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto t = read_trials(dir / "c");
  const std::vector<std::string> header = {"trial", "status", "reason", "fps", "ate", "heap", "param.work",
                                           "param.scale", "param.mode", "param.pyramid", "run_dir"};
  EXPECT_EQ(t.at(0), header);
  ASSERT_EQ(t.size(), 6u);
  for (size_t row = 1; row < t.size(); ++row) {
    EXPECT_EQ(field(t, row, "trial"), std::to_string(row - 1));
    EXPECT_EQ(field(t, row, "status"), "ok") << field(t, row, "reason");
    EXPECT_GT(std::stod(field(t, row, "fps")), 0);
    EXPECT_GT(std::stod(field(t, row, "heap")), 0);
    EXPECT_TRUE(fs::exists(dir / "c" / field(t, row, "run_dir") / "summary.json"));
  }
  // Trial 0 is the plugin's defaults.
  EXPECT_EQ(field(t, 1, "param.work"), "400");
  EXPECT_EQ(field(t, 1, "param.mode"), "plain");
  EXPECT_EQ(field(t, 1, "param.pyramid"), "2,2,2");
  auto front = read_json(dir / "c" / "front.json");
  EXPECT_EQ(front["trials"], 5);
  EXPECT_FALSE(front["front"].empty());
  EXPECT_GT(front["hypervolume"].get<double>(), 0);
  EXPECT_EQ(front["default"]["trial"], 0);
}

TEST(ExploreCli, MixedSpacesStayInsideTheirRanges) {
  TempDir dir;
  auto r = explore(dir / "c", kMixed + "--objectives fps,ate --budget 8 --optimizer random --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto t = read_trials(dir / "c");
  std::set<std::string> modes;
  for (size_t row = 2; row < t.size(); ++row) {
    const std::string work = field(t, row, "param.work");
    EXPECT_EQ(work.find_first_not_of("0123456789"), std::string::npos) << work;
    EXPECT_GE(std::stoi(work), 20);
    EXPECT_LE(std::stoi(work), 2000);
    const double scale = std::stod(field(t, row, "param.scale"));
    EXPECT_GE(scale, 0.01);
    EXPECT_LE(scale, 100);
    modes.insert(field(t, row, "param.mode"));
    const std::string pyramid = field(t, row, "param.pyramid");
    ASSERT_EQ(pyramid.size(), 5u) << pyramid;
    for (size_t i : {0u, 2u, 4u}) EXPECT_TRUE(pyramid[i] >= '1' && pyramid[i] <= '4') << pyramid;
  }
  for (const auto& m : modes) EXPECT_TRUE(m == "plain" || m == "precise" || m == "fast") << m;
  EXPECT_GT(modes.size(), 1u);
}

TEST(ExploreCli, CrashedAndLostTrialsAreInfeasibleAndNeverOnTheFront) {
  TempDir dir;
  auto r = explore(dir / "c", "--space work=20:2000 --space 'fail=none|crash|lost' --objectives fps,ate --budget 8 "
                              "--optimizer random --seed 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto t = read_trials(dir / "c");
  std::set<std::string> feasible;
  bool crashed = false, lost = false;
  for (size_t row = 1; row < t.size(); ++row) {
    const std::string fail = field(t, row, "param.fail"), status = field(t, row, "status");
    const std::string reason = field(t, row, "reason");
    if (fail == "crash") {
      EXPECT_EQ(status, "infeasible");
      EXPECT_NE(reason.find("crashed"), std::string::npos) << reason;
      crashed = true;
    } else if (fail == "lost") {
      EXPECT_EQ(status, "infeasible");
      EXPECT_NE(reason.find("tracking lost in 12 of 12 frames"), std::string::npos) << reason;
      lost = true;
    } else {
      EXPECT_EQ(status, "ok") << reason;
      feasible.insert(field(t, row, "trial"));
    }
  }
  EXPECT_TRUE(crashed && lost) << "seed 1 draws both failures; pick another seed";
  for (const auto& f : read_json(dir / "c" / "front.json")["front"])
    EXPECT_TRUE(feasible.count(std::to_string(f["trial"].get<int>()))) << f.dump();
}

TEST(ExploreCli, ABrokenConstraintMakesATrialInfeasible) {
  TempDir dir;
  auto r = explore(dir / "c", "--space work=20:2000 --objectives fps,ate --constraint 'ate<=0.15' --budget 8 "
                              "--optimizer random");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto t = read_trials(dir / "c");
  size_t broken = 0, kept = 0;
  for (size_t row = 1; row < t.size(); ++row) {
    const double ate = std::stod(field(t, row, "ate"));
    if (ate <= 0.15) {
      EXPECT_EQ(field(t, row, "status"), "ok");
      ++kept;
    } else {
      EXPECT_EQ(field(t, row, "status"), "infeasible");
      EXPECT_NE(field(t, row, "reason").find("constraint ate<=0.15 broken"), std::string::npos);
      ++broken;
    }
  }
  EXPECT_GT(broken, 0u);
  EXPECT_GT(kept, 0u);
  for (const auto& f : read_json(dir / "c" / "front.json")["front"]) EXPECT_LE(f["values"]["ate"].get<double>(), 0.15);
}

TEST(ExploreCli, TheSameSeedProposesTheSameTrials) {
  TempDir dir;
  const std::string args = kMixed + "--objectives fps,ate --budget 4 --optimizer random --seed 7";
  ASSERT_EQ(explore(dir / "a", args).exit_code, 0);
  ASSERT_EQ(explore(dir / "b", args).exit_code, 0);
  ASSERT_EQ(explore(dir / "c", kMixed + "--objectives fps,ate --budget 4 --optimizer random --seed 8").exit_code, 0);
  auto a = read_trials(dir / "a"), b = read_trials(dir / "b"), c = read_trials(dir / "c");
  for (const char* p : {"param.work", "param.scale", "param.mode", "param.pyramid"}) {
    EXPECT_EQ(column(a, p), column(b, p)) << p;
  }
  EXPECT_NE(column(a, "param.scale"), column(c, "param.scale"));
}

TEST(ExploreCli, Nsga2FirstGenerationIsSeededAndHoldsTheDefaults) {
  TempDir dir;
  const std::string args = kMixed + "--objectives fps,ate --budget 8 --optimizer nsga2 --seed 5";
  auto r = explore(dir / "a", args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(explore(dir / "b", args).exit_code, 0);
  auto a = read_trials(dir / "a"), b = read_trials(dir / "b");
  ASSERT_EQ(a.size(), 9u);
  // The first generation does not depend on measured values: identical for one seed.
  for (const char* p : {"param.work", "param.scale", "param.mode", "param.pyramid"}) EXPECT_EQ(column(a, p), column(b, p));
  EXPECT_EQ(field(a, 1, "param.work"), "400");
}

TEST(ExploreCli, Nsga2GoesOnPastTheFirstGeneration) {
  TempDir dir;
  auto r = explore(dir / "c", "--space work=20:2000:log --space 'mode=plain|precise|fast' --objectives fps,ate "
                              "--budget 12 --optimizer nsga2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto t = read_trials(dir / "c");
  ASSERT_EQ(t.size(), 13u);
  EXPECT_EQ(field(t, 12, "trial"), "11");
}

TEST(ExploreCli, TpeIsSeededAndResumesByReplay) {
  if (run_command("${SLAMPERF_PYTHON:-/usr/bin/python3} -c 'import optuna'").exit_code != 0)
    GTEST_SKIP() << "python3-optuna is not installed; skipping --optimizer tpe";
  TempDir dir;
  const std::string args = kMixed + "--objectives fps,ate --budget 3 --optimizer tpe --seed 3";
  auto r = explore(dir / "a", args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto a = read_trials(dir / "a");
  ASSERT_EQ(a.size(), 4u);
  // Raising the budget replays the recorded trials through the seeded sampler (a proposal that
  // differed from a recorded trial would be refused) and runs only the new one.
  auto more = explore(dir / "a", kMixed + "--objectives fps,ate --budget 4 --optimizer tpe --seed 3");
  ASSERT_EQ(more.exit_code, 0) << more.err;
  auto t = read_trials(dir / "a");
  ASSERT_EQ(t.size(), 5u);
  for (size_t row = 1; row < a.size(); ++row) EXPECT_EQ(t[row], a[row]);
}

// Starts `slamperf explore` in the background; returns its pid.
pid_t start_explore(const std::string& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string command = "exec '" + slamperf_exe().string() + "' " + args + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

size_t rows_in(const fs::path& dir) {
  if (!fs::exists(dir / "trials.csv")) return 0;
  auto t = read_trials(dir);
  return t.empty() ? 0 : t.size() - 1;
}

TEST(ExploreCli, ResumesAfterSigkillWithNoTrialLostOrRunTwice) {
  TempDir dir;
  const std::string args = "--space work=1500:2000 --space scale=0.1:10:log --objectives fps,ate --budget 10 "
                           "--optimizer random --seed 4";
  const pid_t pid = start_explore(explore_args(dir / "c", args));
  for (int i = 0; i < 1000 && rows_in(dir / "c") < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  const size_t before = rows_in(dir / "c");
  ASSERT_GE(before, 3u);
  ASSERT_LT(before, 10u) << "the campaign ended before the kill";
  auto first = read_trials(dir / "c");
  const auto stamp = fs::last_write_time(dir / "c" / "trials" / "0000" / "summary.json");

  auto r = explore(dir / "c", args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("resuming"), std::string::npos) << r.out;
  auto t = read_trials(dir / "c");
  ASSERT_EQ(t.size(), 11u);
  for (size_t row = 1; row < t.size(); ++row) EXPECT_EQ(field(t, row, "trial"), std::to_string(row - 1));
  for (size_t row = 1; row < first.size(); ++row) EXPECT_EQ(t[row], first[row]);  // kept as they were
  EXPECT_EQ(fs::last_write_time(dir / "c" / "trials" / "0000" / "summary.json"), stamp);  // not run again

  // The same trials as a campaign that was never interrupted.
  ASSERT_EQ(explore(dir / "fresh", args).exit_code, 0);
  auto fresh = read_trials(dir / "fresh");
  EXPECT_EQ(column(t, "param.work"), column(fresh, "param.work"));
  EXPECT_EQ(column(t, "param.scale"), column(fresh, "param.scale"));
}

TEST(ExploreCli, ResumeRunsAPartialTrialAgainAndDropsATornRow) {
  TempDir dir;
  const std::string args = "--space work=20:2000 --objectives fps,ate --budget 4 --optimizer random";
  ASSERT_EQ(explore(dir / "c", args).exit_code, 0);
  auto complete = read_trials(dir / "c");
  // As if killed while trial 3 ran and while its row was being written.
  std::string csv = read_file(dir / "c" / "trials.csv");
  csv.erase(csv.rfind('\n', csv.size() - 2) + 1);
  {
    std::ofstream out(dir / "c" / "trials.csv", std::ios::trunc);
    out << csv << "3,ok,,12";
  }
  fs::remove_all(dir / "c" / "trials" / "0003");
  fs::create_directories(dir / "c" / "trials" / "0003");
  { std::ofstream(dir / "c" / "trials" / "0003" / "summary.json") << R"({"status": "running", "algorithms": []})"; }

  auto r = explore(dir / "c", args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto t = read_trials(dir / "c");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(field(t, 4, "trial"), "3");
  EXPECT_EQ(field(t, 4, "status"), "ok");
  EXPECT_EQ(field(t, 4, "param.work"), field(complete, 4, "param.work"));
  EXPECT_EQ(read_json(dir / "c" / "trials" / "0003" / "summary.json")["status"], "ok");
}

TEST(ExploreCli, ResumeWithAnotherCommandIsRefused) {
  TempDir dir;
  ASSERT_EQ(explore(dir / "c", "--space work=20:2000 --objectives fps,ate --budget 2 --optimizer random").exit_code, 0);
  auto r = explore(dir / "c", "--space work=20:2000 --objectives fps,ate --budget 2 --optimizer random --seed 9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("another command (seed was 1, now 9)"), std::string::npos) << r.err;
  // A larger budget continues the same campaign.
  auto more = explore(dir / "c", "--space work=20:2000 --objectives fps,ate --budget 3 --optimizer random");
  ASSERT_EQ(more.exit_code, 0) << more.err;
  EXPECT_EQ(read_trials(dir / "c").size(), 4u);
}

TEST(ExploreCli, AForeignNonEmptyFolderIsRefused) {
  TempDir dir;
  fs::create_directories(dir / "mine");
  { std::ofstream(dir / "mine" / "notes.txt") << "keep"; }
  auto r = explore(dir / "mine", "--space work=20:2000 --objectives fps,ate --budget 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "mine" / "trials.csv"));
  EXPECT_TRUE(fs::exists(dir / "mine" / "notes.txt"));
}

struct BadInput {
  const char* args;
  const char* message;
};

TEST(ExploreCli, BadInputIsOneLineAndExit2BeforeAnythingRuns) {
  const BadInput cases[] = {
      {"--space nosuch=1:2 --objectives fps,ate --budget 2", "unknown parameter 'nosuch'"},
      {"--space work=500:100 --objectives fps,ate --budget 2", "empty or inverted range"},
      {"--space work=100:100 --objectives fps,ate --budget 2", "empty or inverted range"},
      {"--space work --objectives fps,ate --budget 2", "expected NAME=LO:HI"},
      {"--space work=1:x --objectives fps,ate --budget 2", "not a range of two numbers"},
      {"--space work=1:5000 --objectives fps,ate --budget 2", "outside work's declared range"},
      {"--space scale=0:1:log --objectives fps,ate --budget 2", "needs LO > 0"},
      {"--space 'mode=plain|slow' --objectives fps,ate --budget 2", "'slow' is not a valid value of mode"},
      {"--space work=20:2000 --objectives fps,energy --budget 2", "energy needs --power"},
      {"--space work=20:2000 --objectives fps,speed --budget 2", "unknown objective 'speed'"},
      {"--space work=20:2000 --objectives fps --budget 2", "at least two objectives"},
      {"--space work=20:2000 --objectives fps,ate --constraint 'ate<<1' --budget 2", "is not a number"},
      {"--space work=20:2000 --objectives fps,ate --constraint 'size<=1' --budget 2", "unknown quantity 'size'"},
      {"--space work=20:2000 --objectives fps,ate --budget 0", "--budget must be at least 1"},
      {"--space work=20:2000 --objectives fps,ate", "no budget given"},
      {"--space work=20:2000 --objectives fps,ate --budget 2 --optimizer annealing", "'annealing' is not available (valid: nsga2, tpe, random)"},
      {"--space work=20:2000 --objectives fps,ate --budget 2 --engine slurm", "--engine slurm needs --boards FILE"},
      {"-p test-tradeoff.work=30 --space work=20:2000 --objectives fps,ate --budget 2", "fixed with -p"},
      {"stray --space work=20:2000 --objectives fps,ate --budget 2", "unexpected argument 'stray'"},
  };
  for (const auto& c : cases) {
    TempDir dir;
    auto r = explore(dir / "c", c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "c")) << c.args;
  }
}

TEST(ExploreCli, RunOptionsTheRunRefusesStopTheCampaignUnrecorded) {
  TempDir dir;
  auto r = explore(dir / "c", "--space work=20:2000 --objectives fps,ate --budget 3 --optimizer random -- --frames 0");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--frames must be >= 1"), std::string::npos) << r.err;
  EXPECT_EQ(read_trials(dir / "c").size(), 1u);  // the header only: nothing recorded as infeasible
}

TEST(ExploreCli, RerNeedsAGroundTruthCloud) {
  TempDir dir;
  const char* plugins = std::getenv("SLAMPERF_PLUGIN_PATH");
  auto r = run_slamperf("explore -i '" + explore_sequence_without_cloud().string() + "' -a '" +
                        (fs::path(plugins ? plugins : ".") / "libtest-tradeoff.so").string() + "' -o '" +
                        (dir / "c").string() + "' --space work=20:2000 --objectives fps,rer --budget 2");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("rer needs a ground-truth point cloud"), std::string::npos) << r.err;
}

}  // namespace
