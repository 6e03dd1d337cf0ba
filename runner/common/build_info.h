// What this binary was built with: version, git hash, optional features.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace slamperf {

struct BuildInfo {
  std::string version;
  std::string git_hash;
  std::string target_arch;
  // (feature name, compiled in?) for every optional dependency.
  std::vector<std::pair<std::string, bool>> features;
};

const BuildInfo& build_info();

}  // namespace slamperf
