// Every registered command and sub-command behaves the same on the command line: --help exits
// 0 and prints its usage and options; an unknown option, an option without its value and a
// missing argument exit 2 with one line in the one wording (docs/cli.md).
#include <algorithm>
#include <regex>
#include <set>
#include <sstream>

#include "tests/support/test_support.h"

using slamperf::test::run_slamperf;

namespace {

// `slamperf help --commands`: "run", "boards detect", ...
std::vector<std::string> command_paths() {
  const auto r = run_slamperf("help --commands");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> paths;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) paths.push_back(line);
  return paths;
}

// `slamperf <path><suffix>` for every path, a few side by side: each test starts one process
// per command, whose start-up is all the time it takes (and under qemu, all its memory).
// Six commands at a time, side by side, started by one shell: not from threads of this test,
// because under qemu-user a fork beside other threads can deadlock the child.
std::vector<slamperf::test::CommandResult> run_each(const std::vector<std::string>& paths, const std::string& suffix) {
  constexpr size_t kSideBySide = 6;
  std::vector<slamperf::test::CommandResult> results;
  for (size_t first = 0; first < paths.size(); first += kSideBySide) {
    const size_t last = std::min(paths.size(), first + kSideBySide);
    slamperf::test::TempDir dir;
    const auto file = [&](size_t i, const char* what) { return "'" + (dir / (std::to_string(i) + what)).string() + "'"; };
    std::string script;
    for (size_t i = first; i < last; ++i)
      script += "{ " + slamperf::test::slamperf_command_line(paths[i] + suffix) + " >" + file(i, ".out") + " 2>" +
                file(i, ".err") + "; echo $? >" + file(i, ".rc") + "; } &\n";
    script += "wait\n";
    slamperf::test::run_command(script);
    for (size_t i = first; i < last; ++i) {
      slamperf::test::CommandResult r;
      r.out = slamperf::test::read_file(dir / (std::to_string(i) + ".out"));
      r.err = slamperf::test::read_file(dir / (std::to_string(i) + ".err"));
      const std::string rc = slamperf::test::read_file(dir / (std::to_string(i) + ".rc"));
      r.exit_code = rc.empty() ? -1 : std::stoi(rc);
      results.push_back(r);
    }
  }
  return results;
}

std::string top_level(const std::string& path) { return path.substr(0, path.find(' ')); }

std::string usage_error(const std::string& path, const std::string& message) {
  return "slamperf " + top_level(path) + ": error: " + message + " (see slamperf " + path + " --help)\n";
}

// The first option in a help text that takes a value ("  -o [ --output ] arg   ..."); Boost
// puts one space between an option and its value, at least two before the description.
std::string option_with_value(const std::string& help) {
  static const std::regex line(R"(^  (?:-\S \[ )?(--[A-Za-z0-9-]+)(?: \])? [^\s\]])");
  std::istringstream in(help);
  for (std::string l; std::getline(in, l);)
    if (std::smatch m; std::regex_search(l, m, line)) return m[1];
  return "";
}

}  // namespace

TEST(CommandModel, EveryCommandIsListedWithItsSubCommands) {
  const auto paths = command_paths();
  const std::set<std::string> listed(paths.begin(), paths.end());
  for (const char* expected :
       {"boards", "boards detect", "boards list", "boards simulate", "convert", "convert euroc", "convert iclnuim",
        "convert rgbd-folder", "convert tum", "deploy", "eval", "eval-cloud", "export-gt", "generate", "info", "list",
        "params", "power", "power import", "remote", "report", "run", "summary", "sysroot", "sysroot pull",
        "validate", "version"})
    EXPECT_TRUE(listed.count(expected)) << expected;
}

TEST(CommandModel, HelpExitsZeroAndPrintsUsageAndOptions) {
  const auto paths = command_paths();
  const auto results = run_each(paths, " --help");
  for (size_t i = 0; i < paths.size(); ++i) {
    const auto& [path, r] = std::tie(paths[i], results[i]);
    EXPECT_EQ(r.exit_code, 0) << path << "\n" << r.err;
    EXPECT_EQ(r.err, "") << path;
    const std::string usage = r.out.substr(0, r.out.find('\n'));
    EXPECT_TRUE(usage == "usage: slamperf " + path || usage.rfind("usage: slamperf " + path + " ", 0) == 0)
        << path << "\n" << r.out;
    EXPECT_NE(r.out.find("\noptions:\n  -h [ --help ]"), std::string::npos) << path << "\n" << r.out;
  }
  const std::string detect = run_slamperf("boards detect --help").out;
  EXPECT_NE(detect.find("--sysfs-root"), std::string::npos) << detect;
  EXPECT_EQ(run_slamperf("boards detect -h").out, detect);
  EXPECT_EQ(run_slamperf("help boards detect").out, detect);
  EXPECT_NE(run_slamperf("help run").out.find("--frame-timeout"), std::string::npos);
  EXPECT_NE(run_slamperf("boards --help").out.find("\nsub-commands:\n  list "), std::string::npos);
}

TEST(CommandModel, UnknownOptionExitsTwoWithOneWording) {
  const auto paths = command_paths();
  const auto results = run_each(paths, " --no-such-option=1");
  for (size_t i = 0; i < paths.size(); ++i) {
    const auto& [path, r] = std::tie(paths[i], results[i]);
    EXPECT_EQ(r.exit_code, 2) << path;
    EXPECT_EQ(r.err, usage_error(path, "unknown option '--no-such-option'")) << path;
    EXPECT_EQ(r.out, "") << path;
  }
}

TEST(CommandModel, MissingArgumentExitsTwoWithOneWording) {
  const auto paths = command_paths();
  const auto helps = run_each(paths, " --help");
  // An option that takes a value, given last without one; else the command with nothing.
  std::vector<std::string> with_option, without;
  std::vector<std::string> options(paths.size());
  for (size_t i = 0; i < paths.size(); ++i) {
    options[i] = option_with_value(helps[i].out);
    (options[i].empty() ? without : with_option).push_back(options[i].empty() ? paths[i] : paths[i] + " " + options[i]);
  }
  const auto missing_value = run_each(with_option, "");
  for (size_t i = 0, k = 0; i < paths.size(); ++i) {
    if (options[i].empty()) continue;
    const auto& r = missing_value[k++];
    EXPECT_EQ(r.exit_code, 2) << paths[i];
    EXPECT_EQ(r.err, usage_error(paths[i], "missing argument for '" + options[i] + "'")) << paths[i];
  }
  const auto bare = run_each(without, "");
  std::set<std::string> takes_nothing;
  for (size_t i = 0; i < without.size(); ++i) {
    const auto& [path, r] = std::tie(without[i], bare[i]);
    if (r.exit_code == 0) {  // `boards` alone lists the profiles
      takes_nothing.insert(path);
      continue;
    }
    EXPECT_EQ(r.exit_code, 2) << path;
    EXPECT_EQ(r.err.rfind("slamperf " + top_level(path) + ": error: missing ", 0), 0u) << path << "\n" << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << path << "\n" << r.err;
  }
  // Commands that take no value at all; a new one belongs here only if it really takes none.
  EXPECT_EQ(takes_nothing, (std::set<std::string>{"boards", "boards list", "list", "version"}));
}

TEST(CommandModel, UnknownSubCommandAndExtraArgumentsAreUsageErrors) {
  const struct {
    const char *args, *path, *message;
  } cases[] = {
      {"boards frobnicate", "boards", "unknown sub-command 'frobnicate' (list, detect, simulate)"},
      {"sysroot", "sysroot", "missing sub-command (pull)"},
      {"convert", "convert", "missing format (tum, iclnuim, euroc, rgbd-folder)"},
      {"info a.spseq b.spseq", "info", "unexpected argument 'b.spseq'"},
      {"eval --ref a --est b --ref c", "eval", "option '--ref' given more than once"},
      {"eval --ref a", "eval", "missing required option '--est'"},
      {"params", "params", "missing argument <algo>"},
      {"report -o x", "report", "missing argument <run-dir>"},
      {"power import --run x", "power import", "missing argument <trace>"},
  };
  for (const auto& c : cases) {
    const auto r = run_slamperf(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, usage_error(c.path, c.message)) << c.args;
  }
}

// remote checks the run it forwards against run's own options, before it connects anywhere.
TEST(CommandModel, RemoteRefusesWhatRunRefusesInTheSameWords) {
  for (const std::string bad : {"--no-such-option", "--frames", "--frames abc", "--frames 2 --frames 3"}) {
    const auto local = run_slamperf("run -i x.spseq -a test-noop " + bad);
    const auto remote = run_slamperf("remote --host nobody@127.0.0.1:1 -- run -i x.spseq -a test-noop " + bad);
    EXPECT_EQ(local.exit_code, 2) << bad;
    EXPECT_EQ(remote.exit_code, 2) << bad;
    const std::string prefix = "slamperf run: error: ";
    ASSERT_EQ(local.err.rfind(prefix, 0), 0u) << local.err;
    EXPECT_EQ(remote.err, "slamperf remote: error: " + local.err.substr(prefix.size())) << bad;
  }
  const auto r = run_slamperf("remote --host nobody@127.0.0.1:1 -- run -a test-noop");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "slamperf remote: error: no input given (-i <file|dir>)\n");
}
