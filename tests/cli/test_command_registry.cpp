// The registry in-process: sub-command dispatch, the Invocation a handler gets, and commands
// that still parse their own words (cli::parse_options) getting the same wording.
#include <gtest/gtest.h>

#include "cli/command_registry.h"
#include "common/error.h"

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

int parses_itself(const Args& args) {
  po::options_description options;
  std::string output;
  options.add_options()("help,h", "this help")("output,o", po::value(&output)->required(), "a file");
  po::variables_map vm;
  if (!slamperf::cli::parse_options(args, options, {}, vm)) return 0;
  seen_output = output;
  return 5;
}

const slamperf::cli::Command kGroup{"group", "a test group", nullptr, {{"sub", "a sub-command", record}}};
const slamperf::cli::Command kOwn = slamperf::cli::make_command("own", "parses its words itself", parses_itself);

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

TEST(CommandRegistry, ACommandParsingItsOwnWordsGetsTheSameWording) {
  EXPECT_EQ(slamperf::cli::run_command(kOwn, {"own", "--output=y"}), 5);
  EXPECT_EQ(seen_output, "y");
  EXPECT_EQ(usage_error(kOwn, {"own", "--bogus"}), "unknown option '--bogus' (see slamperf own --help)");
  EXPECT_EQ(usage_error(kOwn, {"own", "-o"}), "missing argument for '--output' (see slamperf own --help)");
  EXPECT_EQ(usage_error(kOwn, {"own"}), "missing required option '--output' (see slamperf own --help)");
}
