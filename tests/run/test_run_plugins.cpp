// Plugin loading errors, `slamperf list`, `slamperf params`, sensor matching.
#include <fstream>

#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::test;

namespace {

CommandResult run_with(const std::string& algo) {
  TempDir out;
  return run_slamperf("run -i '" + rgbd_sequence().string() + "' -a " + algo + " -o '" + out.path().string() + "'");
}

}  // namespace

TEST(RunPlugins, WrongAbiNamesThePathAndBothVersions) {
  fs::path so = test_plugin("test-wrong-abi");
  auto r = run_with("'" + so.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(so.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("plugin ABI 99.0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("supports ABI 1.2"), std::string::npos) << r.err;
}

TEST(RunPlugins, MissingEntrySymbolIsNamed) {
  fs::path so = test_plugin("test-no-entry");
  auto r = run_with("'" + so.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(so.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no entry symbol 'slamperf_plugin_entry'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("undefined symbol"), std::string::npos) << "dlerror() is shown: " << r.err;
}

TEST(RunPlugins, UnknownPluginListsTheSearchPath) {
  auto r = run_with("no-such-plugin");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no plugin 'no-such-plugin'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(std::getenv("SLAMPERF_PLUGIN_PATH")), std::string::npos) << r.err;
}

TEST(RunPlugins, NotASharedLibraryShowsDlerror) {
  TempDir dir;
  fs::path fake = dir / "libfake.so";
  std::ofstream(fake) << "not an ELF file";
  auto r = run_with("'" + fake.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot load plugin '" + fake.string() + "'"), std::string::npos) << r.err;
}

TEST(RunPlugins, DatasetLackingTheSensorsIsAClearError) {
  auto r = run_with("test-stereo-imu");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("offers rgb+depth"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("needs grey+imu+stereo"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(RunPlugins, ListShowsPluginsWithTheirSensorSets) {
  auto r = run_slamperf("list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("test-noop"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rgb+depth | rgb | grey"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("libtest-wrong-abi.so not loadable"), std::string::npos) << r.out;
}

TEST(RunPlugins, ParamsShowsEveryDeclaration) {
  auto r = run_slamperf("params test-params");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"flag", "bool", "count", "[1, 10]", "level", "1|2|4|8", "ratio", "float", "method",
                        "fast|accurate", "pyramid", "int-vector", "volume", "double-vector", "x3", "tags",
                        "string-vector", "a string choice"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  auto j = run_slamperf("params test-params --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  auto decl = nlohmann::json::parse(j.out)["parameters"];
  ASSERT_EQ(decl.size(), 10u);
  EXPECT_EQ(decl[1]["name"], "count");
  EXPECT_EQ(decl[1]["min"], 1);
  EXPECT_EQ(decl[1]["max"], 10);
  auto none = run_slamperf("params no-such-plugin");
  EXPECT_EQ(none.exit_code, 1);
}
