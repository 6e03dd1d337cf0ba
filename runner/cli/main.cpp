// slamperf: benchmark SLAM algorithms for speed, accuracy, memory and energy per frame.
// Dispatches to the commands registered by each feature folder (cli/command_registry.h).
#include <boost/program_options/errors.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "runner/cli/command_registry.h"
#include "runner/cli/option_errors.h"
#include "runner/common/error.h"
#include "runner/common/printable.h"

namespace {

void print_usage(std::FILE* out) {
  std::fprintf(out, "usage: slamperf <command> [options]   (slamperf <command> --help, slamperf help <command>)\n\ncommands:\n");
  for (const auto& c : slamperf::cli::commands())
    std::fprintf(out, "  %-12s %s\n", c.name, c.summary);
}

// `slamperf help --commands`: every command and sub-command, one a line (for completion scripts).
void print_command_paths() {
  for (const auto& c : slamperf::cli::commands()) {
    std::printf("%s\n", c.name);
    for (const auto& sub : c.subcommands) std::printf("%s %s\n", c.name, sub.name);
  }
}

}  // namespace

int main(int argc, char** argv) {
  slamperf::cli::Args args(argv + 1, argv + argc);
  if (args.empty()) {
    print_usage(stderr);
    return 2;
  }
  if (args[0] == "-h" || args[0] == "--help" || (args[0] == "help" && args.size() == 1)) {
    print_usage(stdout);
    return 0;
  }
  if (args[0] == "help" && args[1] == "--commands") {
    print_command_paths();
    return 0;
  }
  if (args[0] == "help") {  // `slamperf help boards detect` is `slamperf boards detect --help`
    args.erase(args.begin());
    if (args[0] == "help" || args[0].rfind('-', 0) == 0) {  // help help, help --help
      print_usage(stdout);
      return 0;
    }
    args.push_back("--help");
  }
  if (args[0] == "--version") args[0] = "version";
  const std::string& name = args[0];
  const auto* command = slamperf::cli::find_command(name);
  if (!command) {
    std::fprintf(stderr, "slamperf: unknown command '%s'\n", slamperf::printable(name).c_str());
    print_usage(stderr);
    return 2;
  }
  try {
    return slamperf::cli::run_command(*command, args);
  } catch (const slamperf::UserError& e) {
    // Messages quote dataset strings (file names from index files): never raw control bytes.
    std::fprintf(stderr, "slamperf %s: error: %s\n", name.c_str(), slamperf::printable(e.what()).c_str());
    return e.exit_code();
  } catch (const boost::program_options::error& e) {  // a command that parses its own words
    std::fprintf(stderr, "slamperf %s: error: %s%s\n", name.c_str(),
                 slamperf::printable(slamperf::cli::option_error_message(e)).c_str(),
                 slamperf::cli::help_hint(name).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slamperf %s: internal error: %s\n", name.c_str(), slamperf::printable(e.what()).c_str());
    return 70;
  }
}
