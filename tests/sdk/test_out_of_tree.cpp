// An out-of-tree plugin builds against the installed SDK alone — with CMake's
// find_package(slamperf) and with pkg-config — and the installed runner loads it.
#include "tests/support/test_support.h"

#include <cstdlib>

namespace fs = std::filesystem;
using slamperf::test::run_command;
using slamperf::test::TempDir;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

class OutOfTree : public ::testing::Test {
 protected:
  void SetUp() override {
    prefix_ = tmp_ / "prefix";
    const std::string bin = std::getenv("SLAMPERF_BINARY_DIR");
    auto r = run_command(std::string(SLAMPERF_CMAKE_COMMAND) + " --install " + q(bin) +
                         " --prefix " + q(prefix_));
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  }
  TempDir tmp_;
  fs::path prefix_;
};

}  // namespace

TEST_F(OutOfTree, BuildsWithFindPackageAndLoadsInTheInstalledRunner) {
  fs::path build = tmp_ / "build";
  auto r = run_command(std::string(SLAMPERF_CMAKE_COMMAND) + " -S " +
                       q(SLAMPERF_OUT_OF_TREE_SOURCE) + " -B " + q(build) +
                       " -DCMAKE_PREFIX_PATH=" + q(prefix_) + " && " + SLAMPERF_CMAKE_COMMAND +
                       " --build " + q(build));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  ASSERT_TRUE(fs::exists(build / "liboot-c-plugin.so"));
  ASSERT_TRUE(fs::exists(build / "liboot-cxx-plugin.so"));

  // Only the entry symbol is exported.
  r = run_command("nm -D --defined-only " + q(build / "liboot-c-plugin.so"));
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("slamperf_plugin_entry"), std::string::npos);
  EXPECT_EQ(r.out.find("configure"), std::string::npos) << r.out;

  // The installed runner finds both through SLAMPERF_PLUGIN_PATH and lists their parameters.
  const std::string env = "SLAMPERF_PLUGIN_PATH=" + q(build) + " ";
  r = run_command(env + q(prefix_ / "bin" / "slamperf") + " list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("oot-c-plugin"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("oot-cxx-plugin"), std::string::npos) << r.out;
  r = run_command(env + q(prefix_ / "bin" / "slamperf") + " params oot-c-plugin");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("speed"), std::string::npos) << r.out;
}

TEST_F(OutOfTree, BuildsWithPkgConfig) {
  fs::path so = tmp_ / "libpkg-plugin.so";
  auto r = run_command("PKG_CONFIG_PATH=" + q(prefix_ / "lib" / "pkgconfig") +
                       " cc -std=c11 -Wall -Werror -fPIC -shared -fvisibility=hidden "
                       "$(PKG_CONFIG_PATH=" + q(prefix_ / "lib" / "pkgconfig") +
                       " pkg-config --cflags slamperf) " +
                       q(fs::path(SLAMPERF_OUT_OF_TREE_SOURCE) / "c_plugin.c") + " -o " + q(so));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(so));
  r = run_command("PKG_CONFIG_PATH=" + q(prefix_ / "lib" / "pkgconfig") +
                  " pkg-config --variable=plugindir slamperf");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("slamperf/plugins"), std::string::npos) << r.out;
}
