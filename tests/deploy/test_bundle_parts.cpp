// The pieces of deploy/remote that need no board: `run` argument rewriting, library lookup in
// a target root (symlinks resolved inside it), ELF architecture, board architecture matching,
// the launcher script, the debug information split off the deployed files, and what the
// deployed runner links.
#include <gtest/gtest.h>

#include <boost/program_options.hpp>

#include <fstream>
#include <set>
#include <iterator>

#include "runner/common/error.h"
#include "runner/deploy/bundle_assembler.h"
#include "runner/deploy/debug_split.h"
#include "runner/deploy/elf_info.h"
#include "runner/deploy/remote_run_args.h"
#include "tests/support/test_support.h"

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

// However the user spelled them, as run's parser reads them (abbreviated, glued, with "="),
// the input and output reach split_run_args in full; the other options stay as typed.
TEST(RemoteRunArgs, CanonicalWordsSpellInputAndOutputInFull) {
  namespace po = boost::program_options;
  po::options_description run;
  std::string input, output;
  std::vector<std::string> algorithms;
  run.add_options()("input,i", po::value(&input))("output,o", po::value(&output))("overwrite", po::bool_switch())(
      "algorithm,a", po::value(&algorithms)->composing());
  const std::vector<std::string> typed = {"--inp", "a.spseq", "-akfusion-cpp", "--out=res", "--overw"};
  const auto parsed = po::command_line_parser(typed).options(run).run();
  const auto words = canonical_run_words(parsed.options);
  EXPECT_EQ(words, (std::vector<std::string>{"run", "--input", "a.spseq", "-akfusion-cpp", "--output", "res",
                                              "--overwrite"}));
  const auto split = split_run_args(words);
  ASSERT_EQ(split.input_slots.size(), 1u);
  EXPECT_EQ(split.args[split.input_slots[0]], "a.spseq");
  EXPECT_EQ(split.output.value_or(""), "res");
  EXPECT_TRUE(split.overwrite);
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

namespace {

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

// What goes to the board loses its DWARF sections but names its debug file (.gnu_debuglink);
// the debug file keeps them. Section names are in each file's section-name table.
TEST(DebugSplit, DeployedCopyLinksToADebugFileThatKeepsTheDwarf) {
  TempDir tmp;
  // A small plugin of this build (built with -g like the runner), so the test stays quick.
  const fs::path original = slamperf::test::slamperf_exe().parent_path().parent_path() / "plugins" / "libtest-noop.so";
  ASSERT_TRUE(fs::exists(original)) << original;
  const fs::path copy = tmp / "libtest-noop.so", debug = tmp / "libtest-noop.so.debug";
  if (file_text(original).find(".debug_info") == std::string::npos)
    GTEST_SKIP() << original << " was built without debug information";
  fs::copy_file(original, copy);
  const std::string objcopy = objcopy_for(SLAMPERF_TEST_TRIPLET);
  write_debug_file(objcopy, copy, debug);
  strip_to_debuglink(objcopy, copy, debug);
  const std::string stripped = file_text(copy), kept = file_text(debug);
  EXPECT_EQ(stripped.find(".debug_info"), std::string::npos);
  EXPECT_NE(stripped.find(".gnu_debuglink"), std::string::npos);
  EXPECT_NE(stripped.find("libtest-noop.so.debug"), std::string::npos);
  EXPECT_NE(kept.find(".debug_info"), std::string::npos);
  EXPECT_LT(fs::file_size(copy), fs::file_size(original));
  EXPECT_EQ(elf_architecture(copy), elf_architecture(original));
  try {
    write_debug_file(objcopy, tmp / "missing", tmp / "missing.debug");
    ADD_FAILURE() << "no error";
  } catch (const slamperf::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
}

// The runner that goes to boards carries no image-codec stack: OpenCV stays in the codec module
// that only `convert` loads, and the runner's whole library closure stays small.
TEST(DeployedRunner, LinksNoOpenCvAndFewLibraries) {
  const fs::path runner = slamperf::test::slamperf_exe();
  const fs::path root = std::string(SLAMPERF_TEST_SYSROOT).empty() ? fs::path("/") : fs::path(SLAMPERF_TEST_SYSROOT);
  std::set<std::string> closure;
  std::vector<fs::path> queue{runner};
  while (!queue.empty()) {
    const fs::path file = queue.back();
    queue.pop_back();
    for (const std::string& soname : elf_needed(file)) {
      EXPECT_EQ(soname.find("opencv"), std::string::npos) << soname << " needed by " << file;
      if (!closure.insert(soname).second) continue;
      const fs::path found = find_library(root, SLAMPERF_TEST_TRIPLET, soname, {});
      ASSERT_FALSE(found.empty()) << soname << " not found under " << root;
      queue.push_back(found);
    }
  }
  std::string all;
  for (const auto& s : closure) all += s + " ";
  // ldd also lists the vdso and the loader: 18 libraries are its goal of 20 lines.
  EXPECT_LE(closure.size(), 18u) << all;
  for (const char* heavy : {"libgdal", "libpoppler", "libhdf5", "libmariadb", "libX11", "libtiff"})
    EXPECT_EQ(all.find(heavy), std::string::npos) << all;
}

// The runner's small third-party libraries are linked from their archives (SLAMPERF_STATIC_DEPS):
// each shared object would cost every `slamperf` process its loading and relocation.
TEST(DeployedRunner, LinksItsSmallLibrariesStatically) {
  if (!SLAMPERF_TEST_STATIC_DEPS) GTEST_SKIP() << "built with SLAMPERF_STATIC_DEPS=OFF";
  for (const std::string& soname : elf_needed(slamperf::test::slamperf_exe()))
    for (const char* lib : {"libyaml-cpp", "libboost", "libcrypto", "liblz4", "libzstd", "libpng", "libjpeg", "libgpiod",
                            "libhwloc", "libz."})
      EXPECT_NE(soname.rfind(lib, 0), 0u) << soname << " is a shared dependency of the runner";
}
