// Optional parts of slamperf built as shared objects and loaded (dlopen) only by the commands
// that need them, so what they link (OpenCV's image codecs, libpapi) is not loaded by every
// command: <executable's dir>/../<libdir>/slamperf/<file>, the same relative place in the
// build tree, an install and a deploy bundle (libexec/slamperf -> lib/slamperf/).
#pragma once

#include <filesystem>
#include <string>

namespace slamperf {

struct RuntimeModule {
  std::filesystem::path file;
  void* handle = nullptr;  // never closed: modules may keep threads and static state until exit
  std::string error;       // why it could not be loaded; empty when handle is set
};

// The folder modules are looked up in, relative to a runner's folder's parent (SLAMPERF_INSTALL_LIBDIR/slamperf).
std::filesystem::path runtime_module_dir();

RuntimeModule open_runtime_module(const std::string& file_name);

}  // namespace slamperf
