// The registry in-process: sub-command dispatch and the Invocation a handler gets.
#include <gtest/gtest.h>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"

namespace po = boost::program_options;
using slamperf::cli::Args;
using slamperf::cli::Invocation;

namespace {

std::string seen_path, seen_output;

int record(Invocation& command) {
  std::string output;
  command.add_options()("output,o", po::value(&output)->required(), "a file");
  if (!command.parse()) return 0;
  seen_path = command.path();
  seen_output = output;
  return 7;
}

const slamperf::cli::Command kGroup{"group", "a test group", nullptr, {{"sub", "a sub-command", record}}};

std::string usage_error(const slamperf::cli::Command& command, const Args& args) {
  try {
    slamperf::cli::run_command(command, args);
  } catch (const slamperf::UsageError& e) {
    return e.what();
  }
  return "(no usage error)";
}

}  // namespace

TEST(CommandRegistry, ASubCommandGetsItsOwnWordsAndPath) {
  EXPECT_EQ(slamperf::cli::run_command(kGroup, {"group", "sub", "-o", "x"}), 7);
  EXPECT_EQ(seen_path, "group sub");
  EXPECT_EQ(seen_output, "x");
  EXPECT_EQ(usage_error(kGroup, {"group", "sub"}), "missing required option '--output' (see slamperf group sub --help)");
  EXPECT_EQ(usage_error(kGroup, {"group"}), "missing sub-command (sub) (see slamperf group --help)");
  EXPECT_EQ(usage_error(kGroup, {"group", "nope"}), "unknown sub-command 'nope' (sub) (see slamperf group --help)");
}
