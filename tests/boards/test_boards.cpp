// Board profiles, detection on every fixture tree, the `boards` command and the simulator.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>

#include "boards/detect/board_detect.h"
#include "boards/profile/board_profile.h"
#include "boards/simulate/sensor_simulator.h"
#include "power/sysfs/sysfs_file.h"
#include "runner/common/error.h"
#include "tests/power/power_fixtures.h"
#include "tests/support/test_support.h"

using namespace slamperf::boards;
using slamperf::test::copy_fixture;
using slamperf::test::fixture;
using slamperf::test::run_slamperf;
using slamperf::test::TempDir;

namespace {

std::vector<std::string> rails_of(const Detection& d) {
  std::vector<std::string> out;
  for (const auto& s : d.sensors.sensors) out.push_back(s.rail);
  return out;
}

}  // namespace

TEST(BoardProfiles, AllElevenAreBuiltInAndValid) {
  std::vector<std::string> names;
  for (const auto& p : builtin_profiles()) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"jetson-agx-orin", "jetson-agx-xavier", "jetson-nano", "jetson-orin-nano",
                                             "jetson-orin-nx", "jetson-tx1", "jetson-tx2", "jetson-xavier-nx",
                                             "linux-host", "odroid-xu3", "odroid-xu4"}));
  const auto& xu3 = find_profile("odroid-xu3");
  ASSERT_EQ(xu3.clusters.size(), 2u);
  EXPECT_EQ(xu3.cluster("big")->cpus, (std::vector<int>{4, 5, 6, 7}));
  EXPECT_EQ(xu3.scope_rails, (std::vector<std::string>{"A15", "A7", "GPU", "MEM"}));
  const auto& nano = find_profile("jetson-nano");
  EXPECT_EQ(nano.scope_rails, (std::vector<std::string>{"POM_5V_IN"}));
  EXPECT_EQ(nano.rails[1].parent, "POM_5V_IN");
  EXPECT_EQ(find_profile("jetson-agx-orin").scope_rails.size(), 4u);  // no input rail: sum
  EXPECT_THROW(find_profile("odroid-c2"), slamperf::UserError);
}

TEST(BoardProfiles, ScopeThatAddsAParentToItsChildIsRejected) {
  const std::string yaml = R"(name: bad
description: x
rails:
  - {name: VDD_IN, unit: W, sensors: [{driver: ina3221-hwmon}]}
  - {name: VDD_SOC, unit: W, parent: VDD_IN, sensors: [{driver: ina3221-hwmon}]}
scope_total: {rails: [VDD_IN, VDD_SOC]}
)";
  try {
    parse_profile(yaml, "bad.yaml");
    FAIL();
  } catch (const slamperf::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml: scope_total adds VDD_IN and its sub-rail VDD_SOC"), std::string::npos);
  }
  EXPECT_THROW(parse_profile("name: [unclosed", "broken.yaml"), slamperf::UserError);
  EXPECT_THROW(parse_profile("name: x\ndescription: y\nrails:\n  - {name: A, unit: W, parent: B, sensors: [{driver: hwmon}]}\n",
                             "parent.yaml"),
               slamperf::UserError);
}

TEST(BoardProfiles, CpuLists) {
  EXPECT_EQ(parse_cpu_list("0,3-5", "x"), (std::vector<int>{0, 3, 4, 5}));
  EXPECT_EQ(format_cpu_list({0, 3, 4, 5, 7}), "0,3-5,7");
  EXPECT_THROW(parse_cpu_list("2-1", "x"), slamperf::UserError);
  EXPECT_THROW(parse_cpu_list("a", "x"), slamperf::UserError);
}

struct FixtureCase {
  const char* tree;
  const char* board;
  std::vector<std::string> rails;
};

class DetectFixture : public testing::TestWithParam<FixtureCase> {};

TEST_P(DetectFixture, IdentifiesTheBoardAndItsRails) {
  const auto& c = GetParam();
  const auto d = detect_board(fixture(c.tree), "auto");
  EXPECT_EQ(d.profile->name, c.board) << d.reason;
  EXPECT_EQ(rails_of(d), c.rails) << d.reason;
  for (const auto& s : d.sensors.sensors) EXPECT_GT(s.period_s, 0) << s.rail;
}

INSTANTIATE_TEST_SUITE_P(
    AllFixtures, DetectFixture,
    testing::Values(FixtureCase{"odroid-xu3-vendor", "odroid-xu3", {"A15", "A7", "GPU", "MEM"}},
                    FixtureCase{"odroid-xu3-mainline", "odroid-xu3", {"A15", "A7", "GPU", "MEM"}},
                    FixtureCase{"odroid-xu4", "odroid-xu4", {}},
                    FixtureCase{"odroid-xu4-vendor", "odroid-xu4", {}},
                    FixtureCase{"jetson-nano-jp4", "jetson-nano", {"POM_5V_IN", "POM_5V_GPU", "POM_5V_CPU"}},
                    FixtureCase{"jetson-tx2-jp4", "jetson-tx2",
                                {"VDD_IN", "VDD_SYS_CPU", "VDD_SYS_DDR", "VDD_SYS_GPU", "VDD_SYS_SOC", "VDD_4V0_WIFI"}},
                    FixtureCase{"jetson-orin-nx-jp5", "jetson-orin-nx", {"VDD_IN", "VDD_CPU_GPU_CV", "VDD_SOC"}},
                    FixtureCase{"jetson-agx-orin-jp6", "jetson-agx-orin",
                                {"VDD_GPU_SOC", "VDD_CPU_CV", "VIN_SYS_5V0", "VDDQ_VDD2_1V8AO"}},
                    FixtureCase{"linux-host-rapl", "linux-host", {"package-0", "package-0/core", "package-0/uncore"}}),
    [](const auto& test_info) {
      std::string n = test_info.param.tree;
      for (auto& ch : n) if (ch == '-') ch = '_';
      return n;
    });

TEST(Detect, StateAndScope) {
  const auto d = detect_board(fixture("odroid-xu3-vendor"), "auto");
  EXPECT_EQ(d.model, "Hardkernel ODROID-XU3 board based on EXYNOS5422");
  ASSERT_EQ(d.cpus.size(), 8u);
  EXPECT_EQ(d.cpus[4].capacity, 1024);
  EXPECT_EQ(d.cpus[0].max_khz, 1400000);
  EXPECT_EQ(d.cpus[7].governor, "performance");
  ASSERT_EQ(d.temperatures.size(), 5u);
  EXPECT_DOUBLE_EQ(d.temperatures[3].celsius, 47.0);
  const auto host = detect_board(fixture("linux-host-rapl"), "auto");
  auto scope = scope_indices(*host.profile, host.sensors.sensors);
  ASSERT_EQ(scope.size(), 1u);  // the package, never package + its cores
  EXPECT_EQ(host.sensors.sensors[scope[0]].rail, "package-0");
  EXPECT_NE(detect_board(fixture("odroid-xu4-vendor"), "auto").reason.find("no odroid-xu3 sensor answers"),
            std::string::npos);
  // Probing does not enable the vendor sensors; only a run does.
  EXPECT_EQ(slamperf::test::read_file(fixture("odroid-xu3-vendor") / "sys/bus/i2c/drivers/INA231/3-0040/enable"), "0\n");
}

TEST(BoardsCommand, ListsProfilesAndDetectsFixtures) {
  auto r = run_slamperf("boards");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("odroid-xu3         4+4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("jetson-agx-orin"), std::string::npos);
  r = run_slamperf("boards detect --sysfs-root " + fixture("jetson-orin-nx-jp5").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("board: jetson-orin-nx"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("VDD_IN           ina3221-hwmon  period   0.0070 s  /sys/bus/i2c/drivers/ina3221/1-0040/hwmon/hwmon1 channel 1"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("total energy scope: VDD_IN"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("governor schedutil 729 MHz (115 MHz .. 1984 MHz)"), std::string::npos) << r.out;
}

TEST(BoardsCommand, BadInputIsOneClearLine) {
  auto r = run_slamperf("boards detect --sysfs-root /nonexistent/root");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--sysfs-root /nonexistent/root: not a directory"), std::string::npos) << r.err;
  r = run_slamperf("boards detect --board odroid-c2 --sysfs-root " + fixture("odroid-xu4").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown board 'odroid-c2'"), std::string::npos) << r.err;
  r = run_slamperf("boards detect --bogus");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = run_slamperf("boards detect --sysfs-root / --sysfs-root /");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = run_slamperf("boards frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = run_slamperf("boards simulate --board odroid-xu3");
  EXPECT_EQ(r.exit_code, 2) << r.err;  // --root is required
}

TEST(Simulator, Xu3VendorValuesFollowLoadAndEnable) {
  TempDir dir;
  const auto root = copy_fixture("odroid-xu3-vendor", dir.path());
  const auto w = root / "sys/bus/i2c/drivers/INA231/3-0040/sensor_W";
  SimulatorOptions o{root, 0.3, 0, 1.0};
  std::atomic<bool> stop{false};
  auto stats = run_simulator(find_profile("odroid-xu3"), o, stop);
  EXPECT_EQ(stats.sensors, 4u);
  EXPECT_GE(stats.updates, 4u);  // one refresh per 263.8 ms per sensor
  EXPECT_EQ(slamperf::test::read_file(w), "0.000000\n");  // disabled: never refreshes
  std::ofstream(root / "sys/bus/i2c/drivers/INA231/3-0040/enable") << "1\n";
  run_simulator(find_profile("odroid-xu3"), o, stop);
  EXPECT_EQ(slamperf::test::read_file(w), "5.800000\n");  // A15 at full load
}

TEST(Simulator, JetsonAndRaplTreesChange) {
  TempDir dir;
  const auto orin = copy_fixture("jetson-orin-nx-jp5", dir.path());
  std::atomic<bool> stop{false};
  run_simulator(find_profile("jetson-orin-nx"), SimulatorOptions{orin, 0.05, 0, 0.0}, stop);
  // Idle VDD_IN 1.3 W at 5080 mV: 256 mA.
  EXPECT_EQ(slamperf::test::read_file(orin / "sys/bus/i2c/drivers/ina3221/1-0040/hwmon/hwmon1/curr1_input"), "256\n");
  const auto rapl = copy_fixture("linux-host-rapl", dir.path());
  run_simulator(find_profile("linux-host"), SimulatorOptions{rapl, 0.2, 0, 1.0}, stop);
  auto e = slamperf::power::read_number(rapl / "sys/class/powercap/intel-rapl:0/energy_uj");
  ASSERT_TRUE(e);
  EXPECT_LT(*e, 262143000000.0);  // 15 W for 0.2 s wrapped the counter
  EXPECT_THROW(run_simulator(find_profile("jetson-nano"), SimulatorOptions{rapl, 0.1, 0, 1.0}, stop),
               slamperf::UserError);
}
