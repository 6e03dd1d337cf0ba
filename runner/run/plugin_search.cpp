#include "runner/run/plugin_search.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <set>

#include "runner/common/error.h"

namespace fs = std::filesystem;

namespace slamperf::run {
namespace {

fs::path executable_dir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path{} : exe.parent_path();
}

bool is_path(const std::string& s) {
  return s.find('/') != std::string::npos ||
         (s.size() > 3 && s.compare(s.size() - 3, 3, ".so") == 0);
}

}  // namespace

std::vector<fs::path> plugin_search_path() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("SLAMPERF_PLUGIN_PATH")) {
    std::string list = env;
    size_t start = 0;
    while (start <= list.size()) {
      size_t pos = list.find(':', start);
      std::string item = list.substr(start, pos == std::string::npos ? std::string::npos : pos - start);
      if (!item.empty()) dirs.emplace_back(item);
      if (pos == std::string::npos) break;
      start = pos + 1;
    }
  }
  fs::path exe_dir = executable_dir();
  if (!exe_dir.empty()) {
    dirs.push_back(exe_dir.parent_path() / "plugins");
    dirs.push_back(exe_dir.parent_path() / SLAMPERF_INSTALL_LIBDIR / "slamperf" / "plugins");
  }
  return dirs;
}

fs::path find_plugin(const std::string& name_or_path) {
  if (is_path(name_or_path)) {
    fs::path p(name_or_path);
    if (!fs::is_regular_file(p)) throw UserError("plugin file '" + name_or_path + "' does not exist");
    return fs::absolute(p);
  }
  std::string searched;
  for (const auto& dir : plugin_search_path()) {
    fs::path candidate = dir / ("lib" + name_or_path + ".so");
    if (fs::is_regular_file(candidate)) return fs::absolute(candidate);
    searched += (searched.empty() ? "" : ", ") + dir.string();
  }
  throw UserError("no plugin '" + name_or_path + "' (looked for lib" + name_or_path +
                  ".so in " + searched + "; set SLAMPERF_PLUGIN_PATH or give a path to the .so)");
}

std::vector<fs::path> all_plugin_files() {
  std::vector<fs::path> files;
  std::set<std::string> seen;
  for (const auto& dir : plugin_search_path()) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> here;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      std::string fname = e.path().filename().string();
      if (e.is_regular_file() && fname.rfind("lib", 0) == 0 && fname.size() > 6 &&
          fname.compare(fname.size() - 3, 3, ".so") == 0)
        here.push_back(e.path());
    }
    std::sort(here.begin(), here.end());
    for (auto& p : here)
      if (seen.insert(p.filename().string()).second) files.push_back(p);
  }
  return files;
}

}  // namespace slamperf::run
