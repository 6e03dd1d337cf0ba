// Parsing of --host, the ssh/rsync command lines and shell quoting of remote arguments.
#include <gtest/gtest.h>

#include "runner/common/error.h"
#include "runner/deploy/remote_target.h"
#include "tests/support/test_support.h"

using namespace slamperf::deploy;

TEST(RemoteTarget, ParsesUserHostPort) {
  auto t = parse_remote_target("ubuntu@jetson.local:2222", "");
  EXPECT_EQ(t.user, "ubuntu");
  EXPECT_EQ(t.host, "jetson.local");
  ASSERT_TRUE(t.port);
  EXPECT_EQ(*t.port, 2222);
  EXPECT_EQ(t.display(), "ubuntu@jetson.local:2222");
  auto bare = parse_remote_target("odroid", "");
  EXPECT_TRUE(bare.user.empty());
  EXPECT_FALSE(bare.port);
  auto v6 = parse_remote_target("root@[fe80::1]:22", "");
  EXPECT_EQ(v6.host, "fe80::1");
  EXPECT_EQ(*v6.port, 22);
}

TEST(RemoteTarget, RejectsMalformedHostsWithTheOptionName) {
  for (const char* bad : {"", "user@", "@host", "host:", "host:0", "host:70000", "host:22x", "-oProxyCommand=x",
                          "us er@host", "host;rm -rf ~"}) {
    try {
      parse_remote_target(bad, "");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const slamperf::UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("--host"), std::string::npos) << e.what();
    }
  }
}

TEST(RemoteTarget, SshArgvKeepsOptionsBeforeTheLoginAndNeverPrompts) {
  auto t = parse_remote_target("me@board:2200", "/keys/id ed");
  auto argv = ssh_argv(t, "true");
  ASSERT_GE(argv.size(), 4u);
  EXPECT_EQ(argv.front(), "ssh");
  EXPECT_EQ(argv[argv.size() - 3], "--");
  EXPECT_EQ(argv[argv.size() - 2], "me@board");
  EXPECT_EQ(argv.back(), "true");
  const std::string joined = shell_join(argv);
  EXPECT_NE(joined.find("'BatchMode=yes'"), std::string::npos);
  EXPECT_NE(joined.find("'-p' '2200'"), std::string::npos);
  EXPECT_NE(joined.find("'-i' '/keys/id ed'"), std::string::npos);
}

TEST(RemoteTarget, ShellQuotingSurvivesAHostileFileName) {
  const std::string hostile = "a'b; touch pwned $(id) `id` \"q\"";
  slamperf::test::TempDir tmp;
  auto r = slamperf::test::run_command("cd '" + tmp.path().string() + "' && printf '%s' " + shell_quote(hostile));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, hostile);
  EXPECT_FALSE(std::filesystem::exists(tmp / "pwned"));
  EXPECT_EQ(shell_join({"a b", "c"}), "'a b' 'c'");
}
