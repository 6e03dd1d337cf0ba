// `slamperf version` / `slamperf --version`: version, git hash and optional features.
#include <cstdio>

#include "runner/cli/command_registry.h"
#include "runner/common/build_info.h"

namespace {

int run_version(slamperf::cli::Invocation& command) {
  if (!command.parse()) return 0;
  const auto& info = slamperf::build_info();
  std::printf("slamperf %s (git %s, %s)\n", info.version.c_str(), info.git_hash.c_str(),
              info.target_arch.c_str());
  for (const auto& [feature, on] : info.features)
    std::printf("  %-12s %s\n", feature.c_str(), on ? "yes" : "no (not built in)");
  return 0;
}

}  // namespace

SLAMPERF_COMMAND("version", "print version, git hash and optional features", run_version);
