#include "runner/common/runtime_module.h"

#include <dlfcn.h>

namespace fs = std::filesystem;

namespace slamperf {

fs::path runtime_module_dir() { return fs::path(SLAMPERF_INSTALL_LIBDIR) / "slamperf"; }

RuntimeModule open_runtime_module(const std::string& file_name) {
  RuntimeModule m;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  m.file = exe.parent_path().parent_path() / runtime_module_dir() / file_name;
  m.handle = dlopen(m.file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!m.handle) {
    const char* why = dlerror();
    m.error = why ? why : m.file.string() + ": cannot be loaded";
  }
  return m;
}

}  // namespace slamperf
