// Commands of the `slamperf` executable. Each feature folder adds one source file to the
// executable that registers its command, so main.cpp stays thin. A command is a handler that
// declares its options on a cli::Invocation and calls parse() (cli/invocation.h); a command
// with sub-commands (`boards detect`, `power import`) lists them, and the registry picks the
// handler from the next word. Parsing, help and usage errors are the same for all of them.
#pragma once
#include <boost/program_options.hpp>

#include <string>
#include <vector>

#include "runner/cli/invocation.h"

namespace slamperf::cli {

using Handler = int (*)(Invocation& command);

struct SubCommand {
  const char* name;     // "detect"
  const char* summary;  // one line for the parent's --help
  Handler run;
};

struct Command {
  const char* name;     // "convert", "run", ...
  const char* summary;  // one line for `slamperf --help`
  // The command itself; for one with sub-commands, what runs when none is named (nullptr:
  // naming one is required).
  Handler run = nullptr;
  std::vector<SubCommand> subcommands = {};
  const char* subcommand_noun = "sub-command";  // "format" for convert
};

inline Command make_command(const char* name, const char* summary, Handler run) { return {name, summary, run}; }

void register_command(const Command& command);
const std::vector<Command>& commands();  // sorted by name
const Command* find_command(const std::string& name);

// Runs `command` with `args` (args[0] is its name): picks the sub-command, builds the
// Invocation and calls the handler. Usage errors throw UsageError.
int run_command(const Command& command, const Args& args);

struct CommandRegistrar {
  explicit CommandRegistrar(const Command& command) { register_command(command); }
};

}  // namespace slamperf::cli

#define SLAMPERF_CLI_CONCAT2(a, b) a##b
#define SLAMPERF_CLI_CONCAT(a, b) SLAMPERF_CLI_CONCAT2(a, b)
// SLAMPERF_COMMAND("name", "summary", handler): a command without sub-commands.
#define SLAMPERF_COMMAND(name, summary, fn)                                                    \
  static const ::slamperf::cli::CommandRegistrar SLAMPERF_CLI_CONCAT(slamperf_cmd_, __LINE__)( \
      ::slamperf::cli::make_command(name, summary, fn))
// SLAMPERF_COMMAND_GROUP("name", "summary", handler or nullptr, {"sub", "summary", handler}, ...)
#define SLAMPERF_COMMAND_GROUP(name, summary, fn, ...)                                         \
  static const ::slamperf::cli::CommandRegistrar SLAMPERF_CLI_CONCAT(slamperf_cmd_, __LINE__)( \
      ::slamperf::cli::Command{name, summary, fn, {__VA_ARGS__}})
