// `slamperf validate <file>`: reads every frame and prints each check as ok or FAILED with
// the first problem (file and offset). Exit 0 when all pass, 1 otherwise.
#include <boost/program_options.hpp>
#include <cstdio>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/common/printable.h"
#include "runner/dataset/container.h"

namespace po = boost::program_options;

namespace slamperf::dataset {
namespace {

void print_check(const ValidationCheck& c) {
  std::printf("  %-14s %-6s %s\n", c.name.c_str(), c.ok ? "ok" : "FAILED", printable(c.detail).c_str());
}

int run_validate(cli::Invocation& command) {
  std::string file;
  bool stream = false;
  command.usage("<file> [--stream]");
  command.add_options()("stream", po::bool_switch(&stream), "read with pread() instead of mmap");
  command.positional("file", po::value(&file)->required(), "container file");
  if (!command.parse()) return 0;

  std::printf("%s:\n", printable(file).c_str());
  std::vector<ValidationCheck> checks;
  try {
    const Container c = Container::open(file, stream ? ReadMode::Stream : ReadMode::Mmap);
    checks = validate(c);
  } catch (const UserError& e) {
    print_check({"structure", false, e.what()});
    std::fflush(stdout);
    throw;  // and one line on stderr, exit 1
  }
  size_t failed = 0;
  for (const ValidationCheck& c : checks) {
    print_check(c);
    failed += c.ok ? 0 : 1;
  }
  if (failed) {
    std::printf("FAILED: %zu of %zu checks\n", failed, checks.size());
    std::fflush(stdout);
    for (const ValidationCheck& c : checks)
      if (!c.ok) {
        std::fprintf(stderr, "slamperf validate: error: %s: %s\n", c.name.c_str(), printable(c.detail).c_str());
        break;
      }
    return 1;
  }
  std::printf("ok: all %zu checks passed\n", checks.size());
  return 0;
}

}  // namespace
}  // namespace slamperf::dataset

SLAMPERF_COMMAND("validate", "read every frame of a container and check index, CRCs, ordering, sizes",
                 slamperf::dataset::run_validate);
