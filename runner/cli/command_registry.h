// Sub-commands of the `slamperf` executable. Each feature folder adds one source file to the
// executable that registers its command with SLAMPERF_COMMAND, so main.cpp stays thin.
#pragma once
#include <string>
#include <vector>

namespace slamperf::cli {

// Arguments after the command name (argv[0] is the command name itself, for Boost).
using Args = std::vector<std::string>;
using CommandFn = int (*)(const Args& args);

struct Command {
  const char* name;     // "convert", "run", ...
  const char* summary;  // one line for `slamperf --help`
  CommandFn run;
};

void register_command(const Command& command);
const std::vector<Command>& commands();  // sorted by name
const Command* find_command(const std::string& name);

struct CommandRegistrar {
  explicit CommandRegistrar(const Command& command) { register_command(command); }
};

// Parses argv-style vectors with Boost.Program_options; throws UsageError on bad options,
// unknown options and duplicates.
std::vector<const char*> to_argv(const Args& args);

}  // namespace slamperf::cli

#define SLAMPERF_CLI_CONCAT2(a, b) a##b
#define SLAMPERF_CLI_CONCAT(a, b) SLAMPERF_CLI_CONCAT2(a, b)
#define SLAMPERF_COMMAND(name, summary, fn)                                             \
  static const ::slamperf::cli::CommandRegistrar SLAMPERF_CLI_CONCAT(slamperf_cmd_, __LINE__)( \
      ::slamperf::cli::Command{name, summary, fn})
