#include "tests/support/test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace slamperf::test {

fs::path shared_data() {
  const char* env = std::getenv("SLAMPERF_SHARED_DATA");
  if (!env || !*env) return {};
  fs::path p(env);
  return fs::exists(p) ? fs::canonical(p) : fs::path{};
}

ProcessFile::~ProcessFile() {
  std::error_code ec;
  if (!path.empty()) fs::remove(path, ec);
}

fs::path ProcessFile::path_for(const std::string& name, const std::string& extension) {
  const char* bin = std::getenv("SLAMPERF_BINARY_DIR");
  const fs::path dir = fs::path(bin ? bin : ".") / "test-tmp";
  fs::create_directories(dir);
  return dir / (name + "-" + std::to_string(getpid()) + extension);
}

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  const char* bin = std::getenv("SLAMPERF_BINARY_DIR");
  fs::path base = bin ? fs::path(bin) / "test-tmp" : fs::temp_directory_path() / "slamperf-test";
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "tmp";
  for (auto& ch : name)
    if (ch == '/') ch = '_';
  path_ = base / (name + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  if (!std::getenv("SLAMPERF_KEEP_TEST_TMP")) {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
}

fs::path slamperf_exe() {
  const char* bin = std::getenv("SLAMPERF_BINARY_DIR");
  return fs::path(bin ? bin : ".") / "bin" / "slamperf";
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CommandResult run_command(const std::string& command_line) {
  TempDir tmp;
  fs::path out = tmp / "stdout", err = tmp / "stderr";
  std::string full = "( " + command_line + " ) >'" + out.string() + "' 2>'" + err.string() + "'";
  int status = std::system(full.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

std::string slamperf_command_line(const std::string& args) {
#ifdef SLAMPERF_DEFAULT_EMULATOR
  const std::string emulator = SLAMPERF_DEFAULT_EMULATOR;  // "'qemu/emulator.sh' 'aarch64' 'root' "
#else
  const std::string emulator;
#endif
  return emulator + "'" + slamperf_exe().string() + "' " + args;
}

CommandResult run_slamperf(const std::string& args) { return run_command(slamperf_command_line(args)); }

bool process_ended(int pid) {
  const std::string stat = read_file("/proc/" + std::to_string(pid) + "/stat");
  if (stat.empty()) return true;
  const size_t paren = stat.rfind(')');  // the name in parentheses may hold anything
  return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] == 'Z';
}

bool wait_until_no_process_mentions(const std::string& text, int timeout_ms) {
  const std::string self = std::to_string(getpid());
  for (int waited = 0;; waited += 20) {
    bool found = false;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator("/proc", ec)) {
      const std::string pid = entry.path().filename().string();
      if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid == self) continue;
      std::string cmdline = read_file(entry.path() / "cmdline");
      std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
      if (cmdline.find(text) != std::string::npos && !process_ended(std::stoi(pid))) {
        found = true;
        break;
      }
    }
    if (!found) return true;
    if (waited >= timeout_ms) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool running_under_emulation() {
#ifdef SLAMPERF_DEFAULT_EMULATOR
  return true;
#else
  return false;
#endif
}

}  // namespace slamperf::test
