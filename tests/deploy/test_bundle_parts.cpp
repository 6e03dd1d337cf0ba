// The pieces of deploy/remote that need no board: `run` argument rewriting, library lookup in
// a target root (symlinks resolved inside it), ELF architecture, board architecture matching,
// and the launcher script.
#include <gtest/gtest.h>

#include <fstream>

#include "common/error.h"
#include "deploy/bundle_assembler.h"
#include "deploy/elf_info.h"
#include "deploy/remote_run_args.h"
#include "support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::deploy;
using slamperf::test::TempDir;

TEST(RemoteRunArgs, InputsAreMarkedAndTheOutputIsTakenOut) {
  auto r = split_run_args({"run", "-i", "a.spseq", "--input=b dir", "-ic.spseq", "-a", "kfusion-cpp", "-o", "out",
                           "-p", "kfusion-cpp.mu=0.05"});
  ASSERT_EQ(r.input_slots.size(), 3u);
  EXPECT_EQ(r.args[r.input_slots[0]], "a.spseq");
  EXPECT_EQ(r.args[r.input_slots[1]], "b dir");
  EXPECT_EQ(r.args[r.input_slots[2]], "c.spseq");
  EXPECT_EQ(r.args[r.input_slots[1] - 1], "-i");
  ASSERT_TRUE(r.output.has_value());
  EXPECT_EQ(*r.output, "out");
  EXPECT_EQ(std::count(r.args.begin(), r.args.end(), "-o"), 0);
  EXPECT_EQ(r.args.back(), "kfusion-cpp.mu=0.05");
  EXPECT_EQ(split_run_args({"run", "--output=x"}).output.value_or(""), "x");
  EXPECT_EQ(split_run_args({"run", "-ox"}).output.value_or(""), "x");
  EXPECT_THROW(split_run_args({"run", "-i"}), slamperf::UsageError);
  // Words after "--" are not options.
  auto p = split_run_args({"run", "--", "-o", "x"});
  EXPECT_FALSE(p.output.has_value());
  EXPECT_EQ(p.args.size(), 4u);
}

TEST(RemoteRunArgs, OverwriteIsAboutTheLocalFolderAndNotForwarded) {
  auto r = split_run_args({"run", "-i", "a.spseq", "--overwrite", "-a", "kfusion-cpp", "-o", "out"});
  EXPECT_TRUE(r.overwrite);
  EXPECT_EQ(std::count(r.args.begin(), r.args.end(), "--overwrite"), 0);
  EXPECT_FALSE(split_run_args({"run", "-i", "a.spseq"}).overwrite);
}

TEST(FindLibrary, FollowsAbsoluteSymlinksInsideTheRootAndLooksIntoSubfolders) {
  TempDir tmp;
  const fs::path root = tmp / "root";
  fs::create_directories(root / "usr/lib/aarch64-linux-gnu/blas");
  fs::create_directories(root / "etc/alternatives");
  std::ofstream(root / "usr/lib/aarch64-linux-gnu/libfoo.so.1.2") << "x";
  // Absolute as Debian ships alternatives: must resolve inside the root, not on this machine.
  fs::create_symlink("/usr/lib/aarch64-linux-gnu/libfoo.so.1.2", root / "etc/alternatives/libfoo.so.1");
  fs::create_symlink("/etc/alternatives/libfoo.so.1", root / "usr/lib/aarch64-linux-gnu/libfoo.so.1");
  std::ofstream(root / "usr/lib/aarch64-linux-gnu/blas/libblas.so.3") << "b";
  EXPECT_EQ(find_library(root, "aarch64-linux-gnu", "libfoo.so.1", {}),
            root / "usr/lib/aarch64-linux-gnu/libfoo.so.1.2");
  EXPECT_EQ(find_library(root, "aarch64-linux-gnu", "libblas.so.3", {}),
            root / "usr/lib/aarch64-linux-gnu/blas/libblas.so.3");
  EXPECT_TRUE(find_library(root, "aarch64-linux-gnu", "libc.so.6", {}).empty()) << "must not fall back to this machine";
  // The build's own folders come first.
  fs::create_directories(tmp / "build");
  std::ofstream(tmp / "build/libfoo.so.1") << "own";
  EXPECT_EQ(find_library(root, "aarch64-linux-gnu", "libfoo.so.1", {tmp / "build"}), tmp / "build/libfoo.so.1");
}

TEST(ElfInfo, ArchitectureOfThisBuildAndNonElfFilesAreNamed) {
#if defined(__aarch64__)
  const char* expected = "aarch64";
#elif defined(__arm__)
  const char* expected = "armhf";
#else
  const char* expected = "x86_64";
#endif
  EXPECT_EQ(elf_architecture(slamperf::test::slamperf_exe()), expected);
  TempDir tmp;
  std::ofstream(tmp / "text") << "#!/bin/sh\n";
  try {
    elf_architecture(tmp / "text");
    ADD_FAILURE() << "no error";
  } catch (const slamperf::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("not an ELF file"), std::string::npos) << e.what();
  }
}

TEST(ElfInfo, BoardMachinesThatRunAnArchitecture) {
  EXPECT_TRUE(machine_runs("aarch64", "aarch64"));
  EXPECT_TRUE(machine_runs("armv7l", "armhf"));
  EXPECT_TRUE(machine_runs("aarch64", "armhf"));  // 64-bit kernel, 32-bit userland
  EXPECT_FALSE(machine_runs("x86_64", "aarch64"));
  EXPECT_FALSE(machine_runs("armv7l", "aarch64"));
}

TEST(BundleLauncher, RunsTheBundledLoaderOnTheBundledRunner) {
  const std::string s = launcher_script("ld-linux-aarch64.so.1");
  EXPECT_EQ(s.rfind("#!/bin/sh\n", 0), 0u);
  EXPECT_NE(s.find("\"$here/lib/ld-linux-aarch64.so.1\" --library-path \"$here/lib\""), std::string::npos) << s;
  EXPECT_NE(s.find("\"$here/libexec/slamperf\" \"$@\""), std::string::npos) << s;
  EXPECT_NE(s.find("exec ${SLAMPERF_BOARD_EMULATOR:-}"), std::string::npos) << s;
}
