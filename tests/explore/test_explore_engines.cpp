// `slamperf explore --engine parallel|slurm --boards FILE`: the trials of a batch run as sweep
// jobs, one per board at a time, on two boards of this machine (`host: local`); GNU parallel
// and a real slurmctld + slurmd as sweep's engine tests start them, skipped where missing.
#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "runner/sweep/job_engine.h"
#include "tests/deploy/sshd_fixture.h"
#include "tests/explore/explore_test_data.h"
#include "tests/sweep/slurm_fixture.h"

namespace fs = std::filesystem;
using namespace slamperf::test;
using slamperf::sweep::Attempt;

namespace {

const std::string kSpace = "--space work=20:2000 --objectives fps,ate --optimizer random --seed 7 ";

// Two boards of this machine, in a sweep plan whose other keys explore ignores.
fs::path write_boards(const fs::path& dir, const std::string& profile = "linux-host") {
  const fs::path file = dir / "plan.yaml";
  std::ofstream(file) << "datasets: [nowhere.spseq]\nrepeats: 3\nboards:\n"
                      << "  - {name: a, profile: " << profile << ", host: local}\n"
                      << "  - {name: b, profile: " << profile << ", host: local}\n";
  return file;
}

std::string boards_arg(const fs::path& file) { return "--boards '" + file.string() + "' "; }

// Column `name` of each trial, by trial number (rows are in the order the trials were recorded).
std::map<std::string, std::string> by_trial(const std::vector<std::vector<std::string>>& t, const std::string& name) {
  std::map<std::string, std::string> out;
  for (size_t row = 1; row < t.size(); ++row) out[field(t, row, "trial")] = field(t, row, name);
  return out;
}

// Every trial recorded ok with its result; both boards used, never two trials at once on one.
// `interrupted`: a kill left attempts that never ended.
std::vector<Attempt> check_campaign(const fs::path& dir, size_t trials, bool interrupted = false) {
  const auto t = read_trials(dir);
  EXPECT_EQ(t.size(), trials + 1);
  std::set<std::string> ids, expected;
  for (size_t trial = 0; trial < trials; ++trial) expected.insert(std::to_string(trial));
  for (size_t row = 1; row < t.size(); ++row) {
    EXPECT_TRUE(ids.insert(field(t, row, "trial")).second) << "trial " << field(t, row, "trial") << " recorded twice";
    EXPECT_EQ(field(t, row, "status"), "ok") << field(t, row, "reason");
    const fs::path run = dir / field(t, row, "run_dir");
    EXPECT_TRUE(fs::exists(run / "manifest.json")) << run;
    // The job's log, of this trial alone (a run prints one "sensors:" line).
    const std::string log = read_file(run.string() + ".log");
    size_t runs = 0;
    for (size_t at = log.find("\nsensors: "); at != std::string::npos; at = log.find("\nsensors: ", at + 1)) ++runs;
    EXPECT_EQ(runs, 1u) << "trial " << field(t, row, "trial") << "'s log:\n" << log;
  }
  EXPECT_EQ(ids, expected);
  const auto attempts = slamperf::sweep::read_attempts(dir / ".engine");
  std::map<std::string, std::vector<Attempt>> by_board;
  for (const Attempt& a : attempts) {
    if (!interrupted) {
      EXPECT_NE(a.end_ns, 0) << "an attempt on " << a.board << " never ended";
    }
    if (a.end_ns != 0) by_board[a.board].push_back(a);
  }
  EXPECT_EQ(by_board.size(), 2u) << "both boards run trials";
  for (auto& [board, list] : by_board) {
    std::sort(list.begin(), list.end(), [](const Attempt& x, const Attempt& y) { return x.begin_ns < y.begin_ns; });
    for (size_t i = 1; i < list.size(); ++i)
      EXPECT_GE(list[i].begin_ns, list[i - 1].end_ns) << "two trials overlapped on board " << board;
  }
  return attempts;
}

#define REQUIRE_PARALLEL() \
  if (!slamperf::sweep::program_on_path("parallel")) GTEST_SKIP() << "GNU parallel not installed (apt-get install parallel)"

TEST(ExploreEngines, ParallelRunsOneTrialPerBoardAndResumes) {
  REQUIRE_PARALLEL();
  TempDir dir;
  const fs::path boards = write_boards(dir.path());
  auto r = explore(dir / "c", kSpace + "--budget 4 --engine parallel " + boards_arg(boards));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto attempts = check_campaign(dir / "c", 4);
  EXPECT_EQ(attempts.size(), 4u) << "each trial ran once";
  const auto manifest = nlohmann::json::parse(read_file(dir / "c" / "trials" / "0001" / "manifest.json"));
  EXPECT_NE(manifest.dump().find("linux-host"), std::string::npos) << "each run gets --board PROFILE";

  // The same campaign with a larger budget: the recorded trials are answered from trials.csv,
  // only the new ones run, with the same proposals a single longer campaign makes.
  TempDir other;
  r = explore(other / "c", kSpace + "--budget 2 --engine parallel " + boards_arg(boards));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  r = explore(other / "c", kSpace + "--budget 4 --engine parallel " + boards_arg(boards));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_EQ(check_campaign(other / "c", 4).size(), 4u) << "no trial ran twice";
  EXPECT_EQ(by_trial(read_trials(dir / "c"), "param.work"), by_trial(read_trials(other / "c"), "param.work"));
}

// explore, GNU parallel and the runs SIGKILLed together (their process group) mid-campaign:
// the same command finishes it, every recorded trial kept as it was, the half-run ones redone.
TEST(ExploreEngines, ParallelResumesAfterExploreIsKilled) {
  REQUIRE_PARALLEL();
  TempDir dir;
  const std::string args = kSpace + "--budget 6 --engine parallel " + boards_arg(write_boards(dir.path()));
  const std::string cmd = "setsid '" + slamperf_exe().string() + "' " + explore_args(dir / "c", args) +
                          " >/dev/null 2>&1 & echo $!";
  const int pid = std::stoi(run_command(cmd).out);
  for (int i = 0; i < 2000; ++i) {  // trial 0 and one more ended
    const auto attempts = slamperf::sweep::read_attempts(dir / "c" / ".engine");
    if (std::count_if(attempts.begin(), attempts.end(), [](const Attempt& a) { return a.end_ns != 0; }) >= 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(-pid, SIGKILL);
  for (int i = 0; i < 200 && !process_ended(pid); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  // parallel puts each job in a process group of its own, and its worker TERMs the job once
  // parallel is gone: the half-run trials may still be saving their results.
  ASSERT_TRUE(wait_until_no_process_mentions((dir / "c").string(), 30000)) << "the killed campaign's runs did not end";
  const auto first = read_trials(dir / "c");
  ASSERT_GE(first.size(), 2u) << "trial 0 was recorded before the kill";
  ASSERT_LT(first.size(), 7u) << "the campaign ended before it was killed";
  std::map<std::string, fs::file_time_type> stamps;
  for (size_t row = 1; row < first.size(); ++row)
    stamps[field(first, row, "run_dir")] = fs::last_write_time(dir / "c" / field(first, row, "run_dir") / "summary.json");

  auto r = explore(dir / "c", args);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("resuming"), std::string::npos) << r.out;
  check_campaign(dir / "c", 6, true);
  const auto t = read_trials(dir / "c");
  for (size_t row = 1; row < first.size(); ++row) EXPECT_EQ(t[row], first[row]);
  for (const auto& [run_dir, stamp] : stamps)
    EXPECT_EQ(fs::last_write_time(dir / "c" / run_dir / "summary.json"), stamp) << run_dir << " ran again";

  // The same trials as a campaign that was never interrupted.
  ASSERT_EQ(explore(dir / "fresh", kSpace + "--budget 6 --jobs 2").exit_code, 0);
  EXPECT_EQ(by_trial(t, "param.work"), by_trial(read_trials(dir / "fresh"), "param.work"));
}

// A board behind ssh (a throwaway sshd with a bundle as `slamperf deploy` leaves it): its trials
// run through `slamperf remote`; a bundle deployed for another profile is refused before any.
TEST(ExploreEngines, ParallelReachesARemoteBoardThroughRemote) {
  REQUIRE_PARALLEL();
  SshdFixture board;
  if (!board.available()) GTEST_SKIP() << "no throwaway sshd: " << board.why_unavailable();
  setenv("SLAMPERF_SSH_CONFIG", board.ssh_config().c_str(), 1);
  const fs::path dest = board.dir() / "slamperf";
  fs::create_directories(dest / "bin");
  std::ofstream(dest / "BUNDLE.json") << R"({"board": "linux-host", "architecture": "x86_64"})";
  std::ofstream(dest / "bin" / "slamperf") << "#!/bin/sh\nexec '" << slamperf_exe().string() << "' \"$@\"\n";
  fs::permissions(dest / "bin" / "slamperf", fs::perms::owner_all);
  TempDir dir;
  const auto boards = [&](const std::string& profile) {
    const fs::path file = dir / ("boards-" + profile + ".yaml");
    std::ofstream(file) << "boards:\n  - {name: here, profile: linux-host, host: local}\n"
                        << "  - {name: there, profile: " << profile << ", host: '" << board.host() << "', identity: '"
                        << board.identity().string() << "', dest: '" << dest.string() << "'}\n";
    return file;
  };
  auto r = explore(dir / "c", kSpace + "--budget 3 --engine parallel " + boards_arg(boards("linux-host")));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  check_campaign(dir / "c", 3);
  // Trial 1 is the first of its batch of two: the second board's (the boards in turn).
  const auto manifest = nlohmann::json::parse(read_file(dir / "c" / "trials" / "0001" / "manifest.json"));
  EXPECT_EQ(manifest["remote"].value("host", ""), board.host()) << manifest.dump(1);

  r = explore(dir / "d", kSpace + "--budget 3 --engine parallel " + boards_arg(boards("odroid-xu4")));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("board there: the bundle on"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("was deployed for linux-host, not odroid-xu4"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "d"));
}

TEST(ExploreEngines, SlurmRunsOneTrialPerBoard) {
  SlurmFixture slurm({"a", "b"});
  if (!slurm.available()) GTEST_SKIP() << "no Slurm cluster here: " << slurm.why_unavailable();
  TempDir dir;
  auto r = explore(dir / "c", kSpace + "--budget 3 --engine slurm " + boards_arg(write_boards(dir.path())));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  check_campaign(dir / "c", 3);
}

TEST(ExploreEngines, BoardsAndEngineMisusedAreUsageErrors) {
  TempDir dir;
  const fs::path boards = write_boards(dir.path());
  struct Case {
    std::string args, message;
  };
  std::vector<Case> cases = {
      {"--engine parallel", "--engine parallel needs --boards FILE"},
      {"--engine slurm", "--engine slurm needs --boards FILE"},
      {boards_arg(boards), "--boards needs --engine parallel or slurm"},
      {"--engine local " + boards_arg(boards), "--boards needs --engine parallel or slurm"},
      {"--engine ssh", "--engine ssh: unknown engine (local, parallel or slurm)"},
      {"--engine parallel --boards '" + (dir / "none.yaml").string() + "'", "cannot read the boards file"},
      {"--engine parallel " + boards_arg(boards) + "-- --frames 12 --board linux-host", "run option --board"},
  };
  if (slamperf::sweep::program_on_path("parallel"))
    cases.push_back({"--engine parallel " + boards_arg(write_boards(dir.path(), "no-such-board")),
                     "plan.yaml:4: board a: "});
  for (const auto& c : cases) {
    auto r = explore(dir / "c", kSpace + "--budget 2 " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "c")) << c.args;
  }
}

}  // namespace
