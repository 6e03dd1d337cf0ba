// `slamperf sysroot pull` against a throwaway sshd on 127.0.0.1 playing the board, whose root is
// a small fake tree (--remote-root), and the ssh failures a user meets: unreachable board,
// rejected key, unknown host key, no rsync on the board.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "runner/common/error.h"
#include "runner/deploy/remote_shell.h"
#include "runner/deploy/sysroot_pull.h"
#include "tests/deploy/sshd_fixture.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::deploy;
using slamperf::test::SshdFixture;
using slamperf::test::TempDir;

namespace {

#define REQUIRE_SSHD(f) \
  if (!(f).available()) GTEST_SKIP() << "no throwaway sshd: " << (f).why_unavailable()

// A board root: a library, an absolute dev symlink as Debian/Ubuntu ship them, a header.
fs::path make_board_root(const TempDir& tmp) {
  fs::path root = tmp / "board root";
  fs::create_directories(root / "lib/aarch64-linux-gnu");
  fs::create_directories(root / "usr/lib/aarch64-linux-gnu");
  fs::create_directories(root / "usr/include");
  std::ofstream(root / "lib/aarch64-linux-gnu/libfoo.so.1") << "ELF";
  fs::create_symlink("/lib/aarch64-linux-gnu/libfoo.so.1", root / "usr/lib/aarch64-linux-gnu/libfoo.so");
  fs::create_symlink("libfoo.so.1", root / "lib/aarch64-linux-gnu/libfoo.so.1.0");
  std::ofstream(root / "usr/include/foo.h") << "int foo(void);\n";
  return root;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const slamperf::UserError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(SysrootPull, CopiesLibAndIncludeAndMakesSymlinksRelative) {
  SshdFixture board;
  REQUIRE_SSHD(board);
  TempDir tmp;
  fs::path root = make_board_root(tmp);
  fs::path out = tmp / "sysroot";
  auto target = parse_remote_target(board.host(), board.identity().string());
  auto r = pull_sysroot(target, out, root.string());
  EXPECT_EQ(r.symlinks_rewritten, 1);
  EXPECT_EQ(slamperf::test::read_file(out / "usr/include/foo.h"), "int foo(void);\n");
  fs::path dev_link = out / "usr/lib/aarch64-linux-gnu/libfoo.so";
  ASSERT_TRUE(fs::is_symlink(dev_link));
  EXPECT_EQ(fs::read_symlink(dev_link), fs::path("../../../lib/aarch64-linux-gnu/libfoo.so.1"));
  EXPECT_EQ(slamperf::test::read_file(dev_link), "ELF");  // resolves inside the copy
  EXPECT_EQ(fs::read_symlink(out / "lib/aarch64-linux-gnu/libfoo.so.1.0"), fs::path("libfoo.so.1"));
  // A second pull mirrors deletions on the board.
  fs::remove(root / "usr/include/foo.h");
  pull_sysroot(target, out, root.string());
  EXPECT_FALSE(fs::exists(out / "usr/include/foo.h"));
}

TEST(SysrootPull, CliReportsTheSysrootAndHowToUseIt) {
  SshdFixture board;
  REQUIRE_SSHD(board);
  TempDir tmp;
  fs::path root = make_board_root(tmp);
  auto r = slamperf::test::run_slamperf("sysroot pull --remote-root '" + root.string() + "' -o '" + (tmp / "s").string() +
                                        "' --identity '" + board.identity().string() + "' --host " + board.host());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 absolute symlinks made relative"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-DSLAMPERF_SYSROOT="), std::string::npos);
  auto dup = slamperf::test::run_slamperf("sysroot pull --host a@b -o x --host c@d");
  EXPECT_EQ(dup.exit_code, 2);
  EXPECT_NE(dup.err.find("host"), std::string::npos) << dup.err;
  auto missing = slamperf::test::run_slamperf("sysroot pull -o x");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("host"), std::string::npos) << missing.err;
}

TEST(SysrootPull, ClearErrorsForUnreachableBoardWrongKeyUnknownHostKey) {
  SshdFixture board;
  REQUIRE_SSHD(board);
  TempDir tmp;
  fs::path root = make_board_root(tmp);
  const std::string user = board.host().substr(0, board.host().find('@'));

  auto unreachable = parse_remote_target(user + "@127.0.0.1:" + std::to_string(slamperf::test::unused_local_port()),
                                         board.identity().string());
  EXPECT_NE(error_of([&] { pull_sysroot(unreachable, tmp / "a", root.string()); }).find("cannot reach"),
            std::string::npos);

  auto wrong_key = parse_remote_target(board.host(), board.wrong_identity().string());
  std::string e = error_of([&] { pull_sysroot(wrong_key, tmp / "b", root.string()); });
  EXPECT_NE(e.find("key rejected"), std::string::npos) << e;

  std::ofstream(board.dir() / "empty_known_hosts").close();
  std::ofstream(board.ssh_config()) << "Host *\n  UserKnownHostsFile " << (board.dir() / "empty_known_hosts").string()
                                    << "\n  GlobalKnownHostsFile /dev/null\n  StrictHostKeyChecking yes\n";
  e = error_of([&] { pull_sysroot(parse_remote_target(board.host(), board.identity().string()), tmp / "c", root.string()); });
  EXPECT_NE(e.find("host key"), std::string::npos) << e;
}

TEST(SysrootPull, BoardWithoutRsyncIsNamed) {
  TempDir bin;
  fs::create_directories(bin / "bin");
  for (const char* tool : {"sh", "true"}) fs::create_symlink(fs::path("/bin") / tool, bin / "bin" / tool);
  SshdFixture board((bin / "bin").string());
  REQUIRE_SSHD(board);
  TempDir tmp;
  fs::path root = make_board_root(tmp);
  std::string e = error_of(
      [&] { pull_sysroot(parse_remote_target(board.host(), board.identity().string()), tmp / "s", root.string()); });
  EXPECT_NE(e.find("rsync is not installed on the board"), std::string::npos) << e;
}
