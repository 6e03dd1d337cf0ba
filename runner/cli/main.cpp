// slamperf: benchmark SLAM algorithms for speed, accuracy, memory and energy per frame.
// Dispatches to the sub-commands registered by each feature folder.
#include <boost/program_options/errors.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "cli/command_registry.h"
#include "common/error.h"
#include "common/printable.h"

namespace {

void print_usage(std::FILE* out) {
  std::fprintf(out, "usage: slamperf <command> [options]   (slamperf <command> --help)\n\ncommands:\n");
  for (const auto& c : slamperf::cli::commands())
    std::fprintf(out, "  %-12s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  std::string name = argv[1];
  if (name == "-h" || name == "--help" || name == "help") {
    print_usage(stdout);
    return 0;
  }
  if (name == "--version") name = "version";
  const auto* command = slamperf::cli::find_command(name);
  if (!command) {
    std::fprintf(stderr, "slamperf: unknown command '%s'\n", name.c_str());
    print_usage(stderr);
    return 2;
  }
  slamperf::cli::Args args(argv + 1, argv + argc);
  try {
    return command->run(args);
  } catch (const slamperf::UserError& e) {
    // Messages quote dataset strings (file names from index files): never raw control bytes.
    std::fprintf(stderr, "slamperf %s: error: %s\n", name.c_str(), slamperf::printable(e.what()).c_str());
    return e.exit_code();
  } catch (const boost::program_options::error& e) {
    std::fprintf(stderr, "slamperf %s: error: %s (see slamperf %s --help)\n", name.c_str(),
                 slamperf::printable(e.what()).c_str(), name.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slamperf %s: internal error: %s\n", name.c_str(), slamperf::printable(e.what()).c_str());
    return 70;
  }
}
