// Helpers shared by all tests: locating real sample data, temp dirs, running the CLI.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace slamperf::test {

// ../shared/data (SLAMPERF_SHARED_DATA); empty path if absent.
std::filesystem::path shared_data();

// Skips the current test with a clear message when ../shared/data/<sub> is missing.
#define SLAMPERF_REQUIRE_SHARED_DATA(sub)                                                  \
  do {                                                                                     \
    if (::slamperf::test::shared_data().empty() ||                                        \
        !std::filesystem::exists(::slamperf::test::shared_data() / (sub)))                 \
      GTEST_SKIP() << "real sample data ../shared/data/" << (sub)                          \
                   << " not found (set SLAMPERF_SHARED_DATA); skipping";                 \
  } while (0)

// A fresh, empty directory under the build tree, removed at the end of the test.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// A file made once per test binary (a generated sequence shared by its tests), removed when the
// binary exits. path_for() names it per process under the build tree's test-tmp/.
struct ProcessFile {
  std::filesystem::path path;
  ProcessFile() = default;
  ProcessFile(const ProcessFile&) = delete;
  ProcessFile& operator=(const ProcessFile&) = delete;
  ~ProcessFile();
  static std::filesystem::path path_for(const std::string& name, const std::string& extension);
};

// Path of the built `slamperf` executable.
std::filesystem::path slamperf_exe();

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs a shell command line, capturing stdout and stderr.
CommandResult run_command(const std::string& command_line);
// Runs `slamperf <args>`.
CommandResult run_slamperf(const std::string& args);
// The shell command line run_slamperf runs (under the emulator in a cross build).
std::string slamperf_command_line(const std::string& args);

// True in a cross build, whose tests run under qemu-user (CMAKE_CROSSCOMPILING_EMULATOR). For
// skipping what cannot work there (an OpenCL driver, hardware counters), never for loosening a check.
bool running_under_emulation();

std::string read_file(const std::filesystem::path& p);

// True once process `pid` has ended: gone, or a zombie waiting for whoever adopted it.
bool process_ended(int pid);

// Waits up to `timeout_ms` until no live process (but this one) has `text` in its command line;
// false if one still has. For the jobs of a killed sweep or explore: GNU parallel's worker ends
// a job whose parallel died with TERM, TERM, TERM, KILL over about 0.4 s, and a TERMed run
// still saves what it measured, so they may write into the campaign after its parent is gone.
bool wait_until_no_process_mentions(const std::string& text, int timeout_ms);

}  // namespace slamperf::test
