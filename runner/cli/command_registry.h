// Sub-commands of the `slamperf` executable. Each feature folder adds one source file to the
// executable that registers its command with SLAMPERF_COMMAND, so main.cpp stays thin.
#pragma once
#include <boost/program_options.hpp>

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

// Parses `args` into `vm` (then notify()), with `positional` mapping bare arguments. On
// --help/-h (an option named "help" in `options`) prints the help to stdout and returns false:
// the command then exits 0. Boost errors propagate (main turns them into a usage error).
bool parse_options(const Args& args, const boost::program_options::options_description& options,
                   const boost::program_options::positional_options_description& positional,
                   boost::program_options::variables_map& vm);

}  // namespace slamperf::cli

#define SLAMPERF_CLI_CONCAT2(a, b) a##b
#define SLAMPERF_CLI_CONCAT(a, b) SLAMPERF_CLI_CONCAT2(a, b)
#define SLAMPERF_COMMAND(name, summary, fn)                                             \
  static const ::slamperf::cli::CommandRegistrar SLAMPERF_CLI_CONCAT(slamperf_cmd_, __LINE__)( \
      ::slamperf::cli::Command{name, summary, fn})
