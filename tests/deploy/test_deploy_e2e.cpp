// `slamperf deploy` + `slamperf remote` end to end: a throwaway sshd on 127.0.0.1 plays the
// board; the bundle of SLAMPERF_DEPLOY_BUILD_DIR (default: this host build; the cross stage
// passes build/aarch64, which then runs on the "board" under qemu-user through binfmt_misc or
// SLAMPERF_DEPLOY_BOARD_EMULATOR) is deployed, a benchmark runs there and its results come
// back. Also: the bundle on an older-glibc root (Debian 11, SLAMPERF_OLD_GLIBC_ROOT), and the
// failures a user meets (unreachable board, wrong key, no rsync, wrong architecture, full
// disk, no bundle, Ctrl-C, a run killed on the board).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/deploy/sshd_fixture.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using slamperf::test::read_file;
using slamperf::test::run_command;
using slamperf::test::run_slamperf;
using slamperf::test::SshdFixture;
using slamperf::test::TempDir;

namespace {

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}
std::string build_dir() { return env_or("SLAMPERF_DEPLOY_BUILD_DIR", env_or("SLAMPERF_BINARY_DIR", ".")); }
std::string board_profile() { return env_or("SLAMPERF_DEPLOY_BOARD", "linux-host"); }
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
// An algorithm every build has (the ARM sysroots lack OpenCV's contrib module, so no
// opencv-rgbd there), with a volume small enough to be quick under qemu-user.
const std::string kAlgo = " -a kfusion-cpp -p kfusion-cpp.volume-resolution=64,64,64 ";

std::string bundle_architecture() {
  std::ifstream in(fs::path(build_dir()) / "bin/slamperf", std::ios::binary);
  unsigned char h[20] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  const int machine = h[18] | (h[19] << 8);
  return machine == 183 ? "aarch64" : machine == 40 ? "armhf" : "x86_64";
}

std::vector<std::string> board_env() {
  std::vector<std::string> env;
  if (const char* emu = std::getenv("SLAMPERF_DEPLOY_BOARD_EMULATOR"); emu && *emu)
    env.push_back(std::string("SLAMPERF_BOARD_EMULATOR=") + emu);
  return env;
}

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read_file(p)); }

size_t csv_rows(const fs::path& p) {
  if (!fs::exists(p)) return 0;
  std::string s = read_file(p);
  size_t n = static_cast<size_t>(std::count(s.begin(), s.end(), '\n'));
  return n > 0 ? n - 1 : 0;
}

// The board's copy of the running benchmark: its result folder and pid file (the board is
// this machine, so the test can look).
fs::path find_in(const fs::path& dir, const std::string& suffix) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return {};
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0) return e.path();
  }
  return {};
}

// A remote command started in the background, for the Ctrl-C and kill tests.
struct Background {
  fs::path pid_file, rc_file, err_file;
  pid_t pid = 0;
  int wait_rc(int seconds) {
    int rc = -1;
    for (int i = 0; i < seconds * 20 && rc < 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::ifstream(rc_file) >> rc;
    }
    return rc;
  }
};

Background start_background(const TempDir& tmp, const std::string& slamperf_args) {
  Background b{tmp / "bg.pid", tmp / "bg.rc", tmp / "bg.err"};
  std::string cmd = "( " + q(slamperf::test::slamperf_exe()) + " " + slamperf_args + " >/dev/null 2>" + q(b.err_file) +
                    " & echo $! > " + q(b.pid_file) + "; wait $!; echo $? > " + q(b.rc_file) + " ) &";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  for (int i = 0; i < 200 && b.pid == 0; ++i) {
    std::ifstream(b.pid_file) >> b.pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return b;
}

// Waits (up to 60 s) until the board's copy of the run that `remote_pid` started has `rows`
// frames; returns the board's result folder (empty on timeout).
fs::path wait_for_board_rows(const fs::path& results, pid_t remote_pid, size_t rows) {
  for (int i = 0; i < 1200; ++i) {
    fs::path run_dir = find_in(results, "-" + std::to_string(remote_pid));
    if (!run_dir.empty() && csv_rows(run_dir / "frames.csv") >= rows) return run_dir;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return {};
}

#define REQUIRE_SSHD(f) \
  if (!(f).available()) GTEST_SKIP() << "no throwaway sshd: " << (f).why_unavailable()

class DeployE2E : public ::testing::Test {
 protected:
  // One board and one deployed bundle for the suite: assembling and copying ~300 MB is the
  // slow part.
  static void SetUpTestSuite() {
    tmp_ = new TempDir;
    board_ = new SshdFixture("", board_env());
    if (!board_->available()) return;
    // The board keeps its bundle between test processes, as a real one does: a redeploy of
    // the same build then copies nothing. One deploy at a time (flock): ctest runs tests in
    // parallel and they share the assembled bundle.
    persistent_ = fs::path(env_or("SLAMPERF_BINARY_DIR", ".")) / "test-tmp" / ("deploy-e2e-" + bundle_architecture());
    fs::create_directories(persistent_);
    dest_ = (persistent_ / "board home" / "slamperf").string();
    auto gen = run_slamperf("generate -o " + q(dataset()) +
                            " --frames 300 --size 64x48 --gt-points 500 --compression none --threads 1");
    ASSERT_EQ(gen.exit_code, 0) << gen.err;
    deploy_ = deploy(dest_);
  }
  static slamperf::test::CommandResult deploy(const std::string& dest, const SshdFixture* board = nullptr) {
    return run_command("flock " + q(persistent_ / "deploy.lock") + " " + q(slamperf::test::slamperf_exe()) + " " +
                       deploy_args(dest, board));
  }
  static void TearDownTestSuite() {
    delete board_;
    delete tmp_;
  }
  static std::string deploy_args(const std::string& dest, const SshdFixture* board = nullptr) {
    if (!board) board = board_;
    return "deploy --board " + board_profile() + " --host " + board->host() + " --identity " + q(board->identity()) +
           " --dest " + q(dest) + " --build-dir " + q(build_dir()) + " --no-build --bundle-dir " +
           q(persistent_ / "bundle");
  }
  static std::string remote_args(const std::string& run_args) {
    return "remote --host " + board_->host() + " --identity " + q(board_->identity()) + " --dest " + q(dest_) + " -- " +
           run_args;
  }
  static fs::path dataset() { return tmp_->path() / "room small.spseq"; }

  static TempDir* tmp_;
  static fs::path persistent_;
  static SshdFixture* board_;
  static std::string dest_;
  static slamperf::test::CommandResult deploy_;
};
TempDir* DeployE2E::tmp_ = nullptr;
fs::path DeployE2E::persistent_;
SshdFixture* DeployE2E::board_ = nullptr;
std::string DeployE2E::dest_;
slamperf::test::CommandResult DeployE2E::deploy_;

}  // namespace

TEST_F(DeployE2E, DeployedBundleRunsABenchmarkAndTheResultsComeBack) {
  REQUIRE_SSHD(*board_);
  ASSERT_EQ(deploy_.exit_code, 0) << deploy_.err << deploy_.out;
  EXPECT_TRUE(deploy_.out.find("deployed bundle") != std::string::npos ||
              deploy_.out.find("already up to date: bundle") != std::string::npos)
      << deploy_.out;
  EXPECT_NE(deploy_.out.find("on the board: slamperf"), std::string::npos) << deploy_.out;
  auto info = read_json(fs::path(dest_) / "BUNDLE.json");
  EXPECT_EQ(info["architecture"], bundle_architecture());
  EXPECT_EQ(info["board"], board_profile());
  for (const char* f : {"bin/slamperf", "libexec/slamperf", "plugins/libkfusion-cpp.so", "lib/libc.so.6", "lib/libstdc++.so.6"})
    EXPECT_TRUE(fs::exists(fs::path(dest_) / f)) << f;
  // The runner and plugins find their libraries relative to themselves.
  auto rpath = run_command("patchelf --print-rpath " + q(fs::path(dest_) / "libexec/slamperf"));
  EXPECT_EQ(rpath.out, "$ORIGIN/../lib\n");

  TempDir out;
  auto r = run_slamperf(remote_args("run -i " + q(dataset()) + kAlgo + "--frames 30 -o " + q(out.path())));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_EQ(summary["algorithms"][0]["frames"]["processed"], 30);
  EXPECT_EQ(csv_rows(out / "frames.csv"), 30u);
  auto manifest = read_json(out / "manifest.json");
  ASSERT_TRUE(manifest.contains("remote")) << manifest.dump(2);
  EXPECT_EQ(manifest["remote"]["bundle_hash"], info["bundle_hash"]);
  EXPECT_EQ(manifest["remote"]["board"], board_profile());
  EXPECT_FALSE(manifest["remote"]["kernel"].get<std::string>().empty());
  EXPECT_TRUE(manifest["remote"]["governors"].is_object());
  EXPECT_TRUE(manifest["remote"]["datasets"][0]["copied"].is_boolean());
  // The run itself happened in the bundle on the board, with the board's dataset copy.
  EXPECT_NE(manifest["algorithms"][0]["path"].get<std::string>().find(dest_ + "/plugins/"), std::string::npos)
      << manifest["algorithms"][0]["path"];
  EXPECT_NE(manifest["dataset"]["path"].get<std::string>().find("cache/datasets/"), std::string::npos);
}

TEST_F(DeployE2E, DatasetIsCopiedOnceAndRedeployCopiesOnlyWhatChanged) {
  REQUIRE_SSHD(*board_);
  ASSERT_EQ(deploy_.exit_code, 0) << deploy_.err;
  TempDir out1, out2;
  auto a = run_slamperf(remote_args("run -i " + q(dataset()) + kAlgo + "--frames 5 -o " + q(out1.path())));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  auto b = run_slamperf(remote_args("run -i " + q(dataset()) + kAlgo + "--frames 5 -o " + q(out2.path())));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(b.err.find("copying"), std::string::npos) << b.err;
  EXPECT_EQ(read_json(out2 / "manifest.json")["remote"]["datasets"][0]["copied"], false);

  // A file name that a shell would run: it reaches the board's shell only single-quoted.
  TempDir evil_dir, out3;
  const fs::path evil = evil_dir / "room $(touch INJECTED) ';touch INJECTED'.spseq";
  fs::copy_file(dataset(), evil);
  std::string quoted_evil = "'";
  for (char c : evil.string()) quoted_evil += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted_evil += "'";
  auto c = run_slamperf(remote_args("run -i " + quoted_evil + kAlgo + "--frames 3 -o " + q(out3.path())));
  EXPECT_EQ(c.exit_code, 0) << c.err;
  std::vector<fs::path> places{fs::path(dest_), fs::current_path(), evil_dir.path()};
  if (const char* home = std::getenv("HOME")) places.emplace_back(home);  // unset under env -i
  for (const fs::path& where : places)
    EXPECT_FALSE(fs::exists(where / "INJECTED")) << "a file name ran as a command (" << where << ")";
  EXPECT_EQ(csv_rows(out3 / "frames.csv"), 3u);

  // A redeploy of the same build copies nothing and keeps the board's dataset cache.
  struct stat before{}, after{};
  ASSERT_EQ(stat((fs::path(dest_) / "libexec/slamperf").c_str(), &before), 0);
  auto again = deploy(dest_);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("already up to date"), std::string::npos) << again.out;
  ASSERT_EQ(stat((fs::path(dest_) / "libexec/slamperf").c_str(), &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino) << "an unchanged runner was copied again";
  EXPECT_TRUE(fs::exists(fs::path(dest_) / "cache/datasets")) << "redeploy removed the dataset cache";
}

TEST_F(DeployE2E, CtrlCStopsTheBoardRunAndPullsWhatWasMeasured) {
  REQUIRE_SSHD(*board_);
  ASSERT_EQ(deploy_.exit_code, 0) << deploy_.err;
  TempDir tmp, out;
  // --realtime paces 300 frames at 30 Hz: 10 s, long enough to stop it in the middle.
  auto bg = start_background(tmp, remote_args("run -i " + q(dataset()) + kAlgo + "--realtime -o " + q(out.path())));
  ASSERT_GT(bg.pid, 0);
  ASSERT_FALSE(wait_for_board_rows(fs::path(dest_) / "results", bg.pid, 5).empty()) << read_file(bg.err_file);
  kill(bg.pid, SIGINT);
  EXPECT_EQ(bg.wait_rc(60), 130) << read_file(bg.err_file);
  EXPECT_NE(read_file(bg.err_file).find("stopping the run"), std::string::npos) << read_file(bg.err_file);
  auto summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["status"], "interrupted");
  const size_t rows = csv_rows(out / "frames.csv");
  EXPECT_GE(rows, 5u);
  EXPECT_LT(rows, 300u);
  EXPECT_EQ(read_json(out / "manifest.json")["remote"]["exit_status"], 130);
}

TEST_F(DeployE2E, RunKilledOnTheBoardStillPullsTheFramesMeasured) {
  REQUIRE_SSHD(*board_);
  ASSERT_EQ(deploy_.exit_code, 0) << deploy_.err;
  TempDir tmp, out;
  auto bg = start_background(tmp, remote_args("run -i " + q(dataset()) + kAlgo + "--realtime -o " + q(out.path())));
  ASSERT_GT(bg.pid, 0);
  const fs::path run_dir = wait_for_board_rows(fs::path(dest_) / "results", bg.pid, 5);
  ASSERT_FALSE(run_dir.empty()) << read_file(bg.err_file);
  const fs::path pid_file = run_dir.string() + ".pid";
  pid_t runner = 0;
  std::ifstream(pid_file) >> runner;
  ASSERT_GT(runner, 0);
  kill(runner, SIGKILL);  // the board's OOM killer, or someone on the board
  const int rc = bg.wait_rc(60);
  EXPECT_EQ(rc, 137) << read_file(bg.err_file);
  EXPECT_NE(read_file(bg.err_file).find("killed by signal 9"), std::string::npos) << read_file(bg.err_file);
  EXPECT_GE(csv_rows(out / "frames.csv"), 5u);
}

TEST_F(DeployE2E, FailuresAreOneClearLineAndNonZero) {
  REQUIRE_SSHD(*board_);
  TempDir tmp;
  // Unreachable board, rejected key.
  SshdFixture* b = board_;
  std::string host_down = "root@127.0.0.1:" + std::to_string(slamperf::test::unused_local_port());
  auto r = run_slamperf("remote --host " + host_down + " -- version");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot reach"), std::string::npos) << r.err;
  r = run_slamperf("remote --host " + b->host() + " --identity " + q(b->wrong_identity()) + " --dest " + q(dest_) + " -- version");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("key rejected"), std::string::npos) << r.err;
  // No bundle where --dest points.
  r = run_slamperf("remote --host " + b->host() + " --identity " + q(b->identity()) + " --dest " + q(tmp / "none") +
                   " -- run -i " + q(dataset()) + " -a opencv-rgbd");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no complete slamperf bundle"), std::string::npos) << r.err;
  // A local input that does not exist.
  r = run_slamperf(remote_args("run -i " + q(tmp / "missing.spseq") + " -a opencv-rgbd"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.spseq' does not exist"), std::string::npos) << r.err;
  // A board build of the wrong architecture for the profile.
  r = run_slamperf("deploy --board " + std::string(bundle_architecture() == "armhf" ? "jetson-nano" : "odroid-xu4") +
                   " --host " + b->host() + " --dest " + q(tmp / "x") + " --build-dir " + q(build_dir()) + " --no-build");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(bundle_architecture() == "armhf" ? "runs aarch64" : "runs armhf"), std::string::npos) << r.err;
}

TEST_F(DeployE2E, ABoardRunThatFailsAtOnceShowsOnlyItsOwnError) {
  REQUIRE_SSHD(*board_);
  ASSERT_EQ(deploy_.exit_code, 0) << deploy_.err;
  TempDir tmp;
  auto r = run_slamperf(remote_args("run -i " + q(dataset()) + " -a no-such-plugin -o " + q(tmp / "out")));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("no-such-plugin"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("pulling"), std::string::npos) << "a pull of results that do not exist: " << r.err;
  EXPECT_FALSE(fs::exists(tmp / "out")) << "a folder for results that do not exist";
}

TEST_F(DeployE2E, TheLocalFolderOfAnEarlierRunIsRefusedOrReplaced) {
  REQUIRE_SSHD(*board_);
  ASSERT_EQ(deploy_.exit_code, 0) << deploy_.err;
  TempDir out;
  const std::string run = "run -i " + q(dataset()) + kAlgo + "--frames 2 -o " + q(out.path());
  ASSERT_EQ(run_slamperf(remote_args(run)).exit_code, 0);
  { std::ofstream(out / "stale.tum") << "0 0 0 0 0 0 0 1\n"; }
  // Refused before the board is asked to run anything.
  auto again = run_slamperf(remote_args(run));
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_NE(again.err.find("pass --overwrite"), std::string::npos) << again.err;
  auto replaced = run_slamperf(remote_args(run + " --overwrite"));
  ASSERT_EQ(replaced.exit_code, 0) << replaced.err;
  EXPECT_FALSE(fs::exists(out / "stale.tum"));
  EXPECT_EQ(csv_rows(out / "frames.csv"), 2u);
  EXPECT_TRUE(read_json(out / "manifest.json").contains("remote"));
}

TEST_F(DeployE2E, BoardWithoutRsyncOrOfAnotherArchitectureIsRefused) {
  REQUIRE_SSHD(*board_);
  TempDir bin, tmp;
  fs::create_directories(bin / "bin");
  for (const char* tool : {"sh", "true", "uname", "mkdir", "rm", "cat", "test"})
    fs::create_symlink(fs::path("/usr/bin") / tool, bin / "bin" / tool);
  {
    SshdFixture no_rsync((bin / "bin").string());
    REQUIRE_SSHD(no_rsync);
    auto r = deploy((tmp / "a").string(), &no_rsync);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("rsync is not installed on the board"), std::string::npos) << r.err;
  }
  // A board whose processor is another architecture: programs run as qemu-user of that one.
  const std::string other = bundle_architecture() == "aarch64" ? "qemu-arm-static" : "qemu-aarch64-static";
  if (run_command("command -v " + other).exit_code != 0) GTEST_SKIP() << other << " not installed";
  SshdFixture foreign("", {"SLAMPERF_BOARD_EMULATOR=" + other});
  REQUIRE_SSHD(foreign);
  auto r = deploy((tmp / "b").string(), &foreign);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot run the " + bundle_architecture() + " bundle"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "b" / "libexec")) << "the bundle was copied to a board that cannot run it";
}

TEST_F(DeployE2E, FullDiskOnTheBoardIsNamed) {
  REQUIRE_SSHD(*board_);
  TempDir tmp;
  fs::path small = tmp / "small disk";
  fs::create_directories(small);
  if (geteuid() != 0 || run_command("mount -t tmpfs -o size=2m tmpfs " + q(small)).exit_code != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs (needs root) to fill the board's disk";
  auto r = deploy((small / "slamperf").string());
  run_command("umount " + q(small));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("disk is full"), std::string::npos) << r.err;
}

// Debian 12's glibc (2.36) is newer than many board images'. The bundle ships its loader and
// libc; on a Debian 11 (glibc 2.31) arm64 root the bare runner fails and the bundle runs.
TEST_F(DeployE2E, BundleRunsOnABoardWithAnOlderGlibc) {
  REQUIRE_SSHD(*board_);
  const std::string old_root = env_or("SLAMPERF_OLD_GLIBC_ROOT", "");
  if (old_root.empty() || !fs::exists(fs::path(old_root) / "bin/sh"))
    GTEST_SKIP() << "SLAMPERF_OLD_GLIBC_ROOT is not set (scripts/deploy-e2e-tests.sh makes a Debian 11 arm64 root)";
  if (bundle_architecture() != "aarch64") GTEST_SKIP() << "the older-glibc root is arm64; this bundle is " << bundle_architecture();
  if (geteuid() != 0 || run_command("command -v unshare && command -v chroot").exit_code != 0)
    GTEST_SKIP() << "needs root, unshare and chroot";
  ASSERT_EQ(deploy_.exit_code, 0) << deploy_.err;
  TempDir tmp;
  const fs::path root = tmp / "bullseye";
  ASSERT_EQ(run_command("cp -a " + q(old_root) + " " + q(root)).exit_code, 0);
  fs::create_directories(root / "proc");
  fs::create_directories(root / "tmp");
  auto d = deploy((root / "opt/slamperf").string());
  ASSERT_EQ(d.exit_code, 0) << d.err;
  fs::copy_file(dataset(), root / "tmp/room.spseq");
  auto in_root = [&](const std::string& command) {
    return run_command("unshare --mount --fork sh -c " +
                       q("mount -t proc proc '" + (root / "proc").string() + "' && chroot '" + root.string() + "' " + command));
  };
  auto libc = in_root("/lib/aarch64-linux-gnu/libc.so.6");
  ASSERT_NE(libc.out.find("release version 2.31"), std::string::npos) << libc.out << libc.err;
  // The runner needs symbols of glibc 2.34 (__libc_start_main@GLIBC_2.34 and others), which
  // the root's 2.31 lacks: started by the root's own loader it cannot run.
  auto needs = run_command("readelf -V " + q(root / "opt/slamperf/libexec/slamperf"));
  EXPECT_NE(needs.out.find("GLIBC_2.34"), std::string::npos) << needs.out.substr(0, 2000);
  auto bare = in_root("/opt/slamperf/libexec/slamperf version");
  EXPECT_NE(bare.exit_code, 0) << bare.out;
  auto version = in_root("/opt/slamperf/bin/slamperf version");
  EXPECT_EQ(version.exit_code, 0) << version.err;
  auto run = in_root("/opt/slamperf/bin/slamperf run -i /tmp/room.spseq" + kAlgo + "--frames 10 -o /tmp/out");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(read_json(root / "tmp/out/summary.json")["status"], "ok");
  EXPECT_EQ(csv_rows(root / "tmp/out/frames.csv"), 10u);
}
