// `slamperf sweep` end to end with each engine: local, GNU parallel over two throwaway sshd
// "boards" on 127.0.0.1, and a real slurmctld + slurmd on this machine. Every test checks from
// the jobs' recorded begin/end times that no two jobs overlapped on one board, and each engine
// has a kill-and-resume test: the sweep's process group is SIGKILLed mid-campaign, `--resume`
// finishes it without running a finished job again.
#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "runner/sweep/job_engine.h"
#include "tests/deploy/sshd_fixture.h"
#include "tests/support/test_support.h"
#include "tests/sweep/slurm_fixture.h"

namespace fs = std::filesystem;
using slamperf::sweep::Attempt;
using slamperf::test::run_command;
using slamperf::test::run_slamperf;
using slamperf::test::SshdFixture;
using slamperf::test::TempDir;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in, nullptr, false);
}

class SweepEngines : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new TempDir;
    auto gen = run_slamperf("generate -o " + q(dataset()) + " --frames 20 --size 32x24 --compression none --threads 1");
    ASSERT_EQ(gen.exit_code, 0) << gen.err;
    boards_[0] = new SshdFixture;
    boards_[1] = new SshdFixture;
    if (!boards_[0]->available() || !boards_[1]->available()) return;
    // One ssh config for both boards (each fixture wrote its own): the engines must hand it on.
    const fs::path cfg = tmp_->path() / "ssh_config";
    std::ofstream(cfg) << "Host *\n  UserKnownHostsFile " << (boards_[0]->dir() / "known_hosts").string() << " "
                       << (boards_[1]->dir() / "known_hosts").string()
                       << "\n  StrictHostKeyChecking yes\n  GlobalKnownHostsFile /dev/null\n  LogLevel ERROR\n";
    setenv("SLAMPERF_SSH_CONFIG", cfg.c_str(), 1);
    // A deployed bundle as `slamperf remote` sees it: BUNDLE.json and a launcher, here the
    // host build's runner (tests/deploy covers the real bundle).
    for (SshdFixture* b : boards_) {
      const fs::path dest = b->dir() / "slamperf";
      fs::create_directories(dest / "bin");
      std::ofstream(dest / "BUNDLE.json") << R"({"board": "linux-host", "architecture": "x86_64"})";
      std::ofstream(dest / "bin" / "slamperf") << "#!/bin/sh\nexec " << q(slamperf::test::slamperf_exe()) << " \"$@\"\n";
      fs::permissions(dest / "bin" / "slamperf", fs::perms::owner_all);
    }
  }
  static void TearDownTestSuite() {
    delete boards_[1];
    delete boards_[0];
    delete tmp_;
  }
  static fs::path dataset() { return tmp_->path() / "room.spseq"; }
  static bool have_boards() { return boards_[0]->available() && boards_[1]->available(); }
  static std::string ssh_board_yaml(int i, const std::string& profile = "linux-host") {
    const SshdFixture* b = boards_[i];
    return "  - {name: ssh-" + std::string(1, char('a' + i)) + ", profile: " + profile + ", host: '" + b->host() +
           "', identity: '" + b->identity().string() + "', dest: '" + (b->dir() / "slamperf").string() + "'}\n";
  }
  static std::string local_boards_yaml() {
    return "  - {name: a, profile: linux-host, host: local}\n  - {name: b, profile: linux-host, host: local}\n";
  }
  fs::path write_plan(const std::string& boards, int repeats) {
    const fs::path plan = work_.path() / "plan.yaml";
    std::ofstream(plan) << "datasets: [" << dataset().string() << "]\nalgorithms:\n  - {alias: noop, plugin: test-noop}\n"
                        << "boards:\n" << boards << "repeats: " << repeats << "\nrun_options: [--frames, 10]\n";
    return plan;
  }
  std::string sweep(const fs::path& plan, const std::string& more) {
    return "sweep " + q(plan) + " -o " + q(out()) + " " + more;
  }
  fs::path out() const { return work_.path() / "sweep out"; }

  // Every job's result is finished, with its manifest; no board ran two jobs at once.
  std::vector<Attempt> check_sweep(size_t jobs) {
    auto batch = slamperf::sweep::read_batch(out() / ".sweep" / "batch.json");
    EXPECT_EQ(batch.jobs.size(), jobs);
    for (const auto& job : batch.jobs) {
      EXPECT_TRUE(slamperf::sweep::job_finished(job.result_dir)) << job.id;
      EXPECT_TRUE(fs::exists(job.result_dir / "manifest.json")) << job.id;
      EXPECT_EQ(read_json(job.result_dir / "summary.json").value("status", ""), "ok") << job.id;
    }
    auto attempts = slamperf::sweep::read_attempts(out() / ".sweep");
    std::map<std::string, std::vector<Attempt>> by_board;
    for (const Attempt& a : attempts)
      if (a.end_ns != 0) by_board[a.board].push_back(a);
    EXPECT_EQ(by_board.size(), batch.boards.size());
    for (auto& [board, list] : by_board) {
      std::sort(list.begin(), list.end(), [](const Attempt& x, const Attempt& y) { return x.begin_ns < y.begin_ns; });
      for (size_t i = 1; i < list.size(); ++i)
        EXPECT_GE(list[i].begin_ns, list[i - 1].end_ns)
            << "jobs " << list[i - 1].index << " and " << list[i].index << " overlapped on " << board;
    }
    return attempts;
  }

  // Starts the sweep in a process group of its own, SIGKILLs the group once `done` jobs ended,
  // then resumes; checks that no job finished before the kill began again.
  void kill_and_resume(const fs::path& plan, const std::string& engine, size_t jobs, bool jobs_outlive_the_sweep) {
    const std::string cmd = "setsid " + q(slamperf::test::slamperf_exe()) + " " + sweep(plan, "--engine " + engine) + " >" +
                            q(work_.path() / "first.log") + " 2>&1 & echo $!";
    const int pid = std::stoi(run_command(cmd).out);
    std::vector<Attempt> before;
    for (int i = 0; i < 1200; ++i) {
      before = slamperf::sweep::read_attempts(out() / ".sweep");
      if (std::count_if(before.begin(), before.end(), [](const Attempt& a) { return a.exit_code == 0; }) >= 1) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    kill(-pid, SIGKILL);
    for (int i = 0; i < 200 && !slamperf::test::process_ended(pid); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    // Jobs of parallel (a process group each, TERMed by its worker once parallel is gone) may
    // still be ending; Slurm's outlive the sweep by design and are waited for by the resume.
    if (!jobs_outlive_the_sweep) {
      ASSERT_TRUE(slamperf::test::wait_until_no_process_mentions(out().string(), 30000))
          << "the killed sweep's jobs did not end";
    }
    before = slamperf::sweep::read_attempts(out() / ".sweep");
    size_t done = 0;
    for (const Attempt& a : before) done += a.exit_code == 0;
    ASSERT_GE(done, 1u);
    ASSERT_LT(done, jobs) << "the sweep ended before it was killed: " << slamperf::test::read_file(work_.path() / "first.log");
    auto again = run_slamperf(sweep(plan, "--engine " + engine + " --resume"));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    auto attempts = check_sweep(jobs);
    std::map<size_t, int> begins;
    for (const Attempt& a : attempts) ++begins[a.index];
    EXPECT_EQ(begins.size(), jobs);
    for (const Attempt& a : before) {
      if (a.exit_code == 0) {
        EXPECT_EQ(begins[a.index], 1) << "job " << a.index << " finished before the kill and ran again";
      }
    }
    if (jobs_outlive_the_sweep) {  // Slurm kept the jobs: the resumed sweep waited for them
      for (const auto& [index, n] : begins) EXPECT_EQ(n, 1) << "job " << index << " was submitted twice";
    }
  }

  TempDir work_;
  static TempDir* tmp_;
  static SshdFixture* boards_[2];
};
TempDir* SweepEngines::tmp_ = nullptr;
SshdFixture* SweepEngines::boards_[2] = {nullptr, nullptr};

#define REQUIRE_BOARDS() \
  if (!have_boards()) GTEST_SKIP() << "no throwaway sshd: " << boards_[0]->why_unavailable() << boards_[1]->why_unavailable()
#define REQUIRE_PARALLEL() \
  if (!slamperf::sweep::program_on_path("parallel")) GTEST_SKIP() << "GNU parallel not installed (apt-get install parallel)"
#define REQUIRE_SLURM(f) \
  if (!(f).available()) GTEST_SKIP() << "no Slurm cluster here: " << (f).why_unavailable()

}  // namespace

TEST_F(SweepEngines, LocalEngineRunsEveryJobOncePerBoardAtATime) {
  auto plan = write_plan(local_boards_yaml(), 2);
  auto r = run_slamperf(sweep(plan, ""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  check_sweep(4);
  EXPECT_TRUE(fs::exists(out() / "b" / "room" / "noop" / "2" / "frames.csv"));
  auto record = read_json(out() / "sweep.json");
  EXPECT_EQ(record["jobs"].size(), 4u);
  EXPECT_EQ(record["jobs"][3]["repeat"], 2);
  // A second sweep into the same folder follows the output-folder rule; --resume has nothing to do.
  r = run_slamperf(sweep(plan, ""));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pass --overwrite to replace it, or --resume to continue the sweep in it"), std::string::npos) << r.err;
  r = run_slamperf(sweep(plan, "--resume"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slamperf::sweep::read_attempts(out() / ".sweep").size(), 4u);
  r = run_slamperf(sweep(write_plan(local_boards_yaml(), 3), "--resume"));  // other jobs: refused
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--resume: the plan's jobs differ"), std::string::npos) << r.err;
  write_plan(local_boards_yaml(), 2);

  // The report aggregates the repeats of each board x dataset x algorithm.
  const fs::path report = work_.path() / "report";
  r = run_slamperf("report " + q(out()) + " -o " + q(report));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(report / "figures" / "sweep-boards.png"));
  std::istringstream csv(slamperf::test::read_file(report / "sweep.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("board,profile,dataset,algorithm,plugin,repeats,ok,fps_mean,fps_std,fps_min,fps_max,", 0), 0u);
  int groups = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_GE(f.size(), 11u) << line;
    const std::string board = f[0];
    EXPECT_EQ(f[5], "2");
    EXPECT_EQ(f[6], "2");
    const double a = read_json(out() / board / "room" / "noop" / "1" / "summary.json")["algorithms"][0]["fps"];
    const double b = read_json(out() / board / "room" / "noop" / "2" / "summary.json")["algorithms"][0]["fps"];
    EXPECT_NEAR(std::stod(f[7]), (a + b) / 2, 1e-6 * (a + b)) << line;
    EXPECT_NEAR(std::stod(f[8]), std::abs(a - b) / std::sqrt(2.0), 1e-6 * (a + b)) << line;  // sample std of two
    EXPECT_DOUBLE_EQ(std::stod(f[9]), std::min(a, b)) << line;
    EXPECT_DOUBLE_EQ(std::stod(f[10]), std::max(a, b)) << line;
    ++groups;
  }
  EXPECT_EQ(groups, 2);
}

TEST_F(SweepEngines, LocalEngineResumesAfterTheSweepIsKilled) {
  kill_and_resume(write_plan(local_boards_yaml(), 4), "local", 8, false);
}

TEST_F(SweepEngines, BadBoardsAreRefusedBeforeAnythingRuns) {
  REQUIRE_BOARDS();
  const int nobody = slamperf::test::unused_local_port();
  auto plan = write_plan(ssh_board_yaml(0) + "  - {name: gone, profile: linux-host, host: 'u@127.0.0.1:" +
                             std::to_string(nobody) + "'}\n", 1);
  auto r = run_slamperf(sweep(plan, ""));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(plan.string() + ":6: board gone: no host serves it: cannot reach"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out()));
  plan = write_plan(ssh_board_yaml(0, "odroid-xu4"), 1);  // the bundle there was deployed for linux-host
  r = run_slamperf(sweep(plan, "--engine parallel"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("was deployed for linux-host, not odroid-xu4"), std::string::npos) << r.err;
  plan = write_plan(local_boards_yaml(), 1);
  std::string text = slamperf::test::read_file(plan);
  text.replace(text.find("test-noop"), 9, "no-such-plugin");
  std::ofstream(plan) << text;
  r = run_slamperf(sweep(plan, ""));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(plan.string() + ":3: algorithm noop: no plugin 'no-such-plugin'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(SweepEngines, AParameterThePluginDoesNotDeclareIsRefusedBeforeAnythingRuns) {
  const fs::path plan = write_plan(local_boards_yaml(), 1);
  std::string text = slamperf::test::read_file(plan);
  text.replace(text.find("plugin: test-noop}"), 18, "plugin: test-noop, params: {bogus: 1}}");
  std::ofstream(plan) << text;
  auto r = run_slamperf(sweep(plan, ""));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(plan.string() + ":3: algorithm noop: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bogus"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(SweepEngines, ParallelRunsOverTwoSshBoardsOneSlotEach) {
  REQUIRE_BOARDS();
  REQUIRE_PARALLEL();
  auto plan = write_plan(ssh_board_yaml(0) + ssh_board_yaml(1), 2);
  auto r = run_slamperf(sweep(plan, "--engine parallel"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  check_sweep(4);
  auto manifest = read_json(out() / "ssh-b" / "room" / "noop" / "1" / "manifest.json");
  EXPECT_EQ(manifest["remote"].value("host", ""), boards_[1]->host());  // ran there, through slamperf remote
  EXPECT_EQ(manifest["remote"].value("board", ""), "linux-host");
}

TEST_F(SweepEngines, ParallelResumesAfterTheSweepIsKilled) {
  REQUIRE_PARALLEL();
  // Boards on this machine: the joblog's resume is under test here, the ssh path above.
  kill_and_resume(write_plan(local_boards_yaml(), 3), "parallel", 6, false);
}

TEST_F(SweepEngines, ParallelDoesNotDependOnTheCallersLoginShell) {
  REQUIRE_PARALLEL();
  // A CI runner or a service account often has nologin as $SHELL, which GNU parallel would run
  // every job with.
  auto plan = write_plan(local_boards_yaml(), 1);
  auto r = run_command("SHELL=/usr/sbin/nologin " + q(slamperf::test::slamperf_exe()) + " " + sweep(plan, "--engine parallel"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  check_sweep(2);
}

TEST_F(SweepEngines, SlurmSerialisesEachBoardWithItsLicence) {
  REQUIRE_BOARDS();
  slamperf::test::SlurmFixture slurm({"ssh-a", "ssh-b"});
  REQUIRE_SLURM(slurm);
  auto plan = write_plan(ssh_board_yaml(0) + ssh_board_yaml(1), 2);
  auto r = run_slamperf(sweep(plan, "--engine slurm"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  check_sweep(4);
  auto manifest = read_json(out() / "ssh-a" / "room" / "noop" / "2" / "manifest.json");
  EXPECT_EQ(manifest["remote"].value("host", ""), boards_[0]->host());
}

TEST_F(SweepEngines, SlurmResumeWaitsForTheJobsItAlreadySubmitted) {
  slamperf::test::SlurmFixture slurm({"a", "b", "c"});
  REQUIRE_SLURM(slurm);
  auto plan = write_plan(local_boards_yaml(), 3);
  kill_and_resume(plan, "slurm", 6, true);
  // A board without a licence of its name is refused before anything is submitted.
  std::string text = slamperf::test::read_file(plan);
  text.replace(text.find("name: b"), 7, "name: z");
  std::ofstream(plan) << text;
  auto r = run_slamperf("sweep " + q(plan) + " --engine slurm -o " + q(work_.path() / "other"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("board z has no Slurm licence"), std::string::npos) << r.err;
}
