#include "runner/deploy/debug_split.h"

#include <cstdlib>
#include <sstream>

#include "runner/common/error.h"
#include "runner/deploy/process.h"

namespace fs = std::filesystem;

namespace slamperf::deploy {
namespace {

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    std::error_code ec;
    if (!dir.empty() && fs::is_regular_file(fs::path(dir) / program, ec)) return true;
  }
  return false;
}

void objcopy(const std::string& program, std::vector<std::string> argv) {
  argv.insert(argv.begin(), program);
  const ProcessResult r = run_process(argv);
  if (r.exit_code == 127) throw UserError(program + " not found (install binutils for the target)");
  if (r.exit_code != 0) throw UserError(program + " " + argv[1] + " " + argv.back() + ": " + last_line(r.err));
}

}  // namespace

std::string objcopy_for(const std::string& triplet) {
  const std::string cross = triplet + "-objcopy";
  return !triplet.empty() && on_path(cross) ? cross : "objcopy";
}

void write_debug_file(const std::string& program, const fs::path& elf, const fs::path& debug_file) {
  objcopy(program, {"--only-keep-debug", "--compress-debug-sections=zlib", elf.string(), debug_file.string()});
}

void strip_to_debuglink(const std::string& program, const fs::path& elf, const fs::path& debug_file) {
  objcopy(program, {"--strip-debug", "--add-gnu-debuglink=" + debug_file.string(), elf.string()});
}

}  // namespace slamperf::deploy
