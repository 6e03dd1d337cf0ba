// The executable's top level: help, version, unknown commands.
#include "tests/support/test_support.h"

using slamperf::test::run_slamperf;

TEST(Cli, HelpListsCommands) {
  auto r = run_slamperf("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("version"), std::string::npos);
}

TEST(Cli, HelpOfHelpIsTheCommandList) {
  const auto list = run_slamperf("--help");
  for (const char* args : {"help", "help help", "help --help", "-h"}) {
    const auto r = run_slamperf(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    EXPECT_EQ(r.out, list.out) << args;
  }
  const auto unknown = run_slamperf("help no-such-command");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown command 'no-such-command'"), std::string::npos) << unknown.err;
}

TEST(Cli, VersionNamesOptionalFeatures) {
  auto r = run_slamperf("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("slamperf "), std::string::npos);
  EXPECT_NE(r.out.find("papi"), std::string::npos);
  EXPECT_NE(r.out.find("opencl"), std::string::npos);
}

TEST(Cli, UnknownCommandFails) {
  auto r = run_slamperf("no-such-command");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("unknown command 'no-such-command'"), std::string::npos);
}

TEST(Cli, NoArgumentsIsUsageError) {
  auto r = run_slamperf("");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}
