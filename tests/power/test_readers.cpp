// Sensor discovery and reading over the fixture trees of boards/fixtures (byte-for-byte copies
// of real layouts), through the injectable root.
#include <gtest/gtest.h>

#include <fstream>

#include "power/sensor/discovery.h"
#include "power/sysfs/sysfs_file.h"
#include "tests/power/power_fixtures.h"
#include "tests/support/test_support.h"

using namespace slamperf::power;
using slamperf::test::copy_fixture;
using slamperf::test::TempDir;

namespace {

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

double read_once(RailSensor& s) {
  double v = -1;
  EXPECT_EQ(s.reader->read(v), ReadStatus::ok) << s.rail;
  return v;
}

const RailSensor& by_rail(const DiscoveryResult& r, const std::string& rail) {
  for (const auto& s : r.sensors)
    if (s.rail == rail) return s;
  ADD_FAILURE() << "rail " << rail << " not found";
  static RailSensor none;
  return none;
}

}  // namespace

TEST(SysfsNumber, ParsesSysfsFormatsAndRejectsGarbage) {
  double v = 0;
  EXPECT_TRUE(parse_number("1.234567\n", v));
  EXPECT_DOUBLE_EQ(v, 1.234567);
  EXPECT_TRUE(parse_number("263808 usec\n", v));
  EXPECT_DOUBLE_EQ(v, 263808);
  EXPECT_TRUE(parse_number("0 ms", v));
  EXPECT_TRUE(parse_number("-12\n", v));
  EXPECT_FALSE(parse_number("", v));
  EXPECT_FALSE(parse_number("garbage\n", v));
  EXPECT_FALSE(parse_number("12abc\n", v));
}

TEST(Ina231Vendor, FindsAllFourRailsEnablesThemAndReadsWatts) {
  TempDir dir;
  const auto root = copy_fixture("odroid-xu3-vendor", dir.path());
  std::vector<SensorRule> rules = {{"A15", "ina231-vendor", 0x40, "", "", 0},
                                   {"MEM", "ina231-vendor", 0x41, "", "", 0},
                                   {"GPU", "ina231-vendor", 0x44, "", "", 0},
                                   {"A7", "ina231-vendor", 0x45, "", "", 0}};
  auto r = discover_sensors(root, rules);
  ASSERT_EQ(r.sensors.size(), 4u);
  EXPECT_TRUE(r.missing.empty());
  auto& a15 = r.sensors[0];
  EXPECT_EQ(a15.location, "/sys/bus/i2c/drivers/INA231/3-0040");
  EXPECT_DOUBLE_EQ(a15.period_s, 0.263808);  // "263808 usec"
  EXPECT_DOUBLE_EQ(read_once(a15), 1.234567);
  // The sensors boot disabled; discovery wrote 1 to enable.
  EXPECT_EQ(slamperf::test::read_file(root / "sys/bus/i2c/drivers/INA231/3-0045/enable"), "1\n");
  // The held-open file sees rewrites (in place, as the driver's sysfs does).
  write(root / "sys/bus/i2c/drivers/INA231/3-0040/sensor_W", "2.500000\n");
  EXPECT_DOUBLE_EQ(read_once(a15), 2.5);
  write(root / "sys/bus/i2c/drivers/INA231/3-0040/sensor_W", "garbage\n");
  double v = 0;
  EXPECT_EQ(a15.reader->read(v), ReadStatus::garbage);
}

TEST(Ina231Vendor, BusNumberIsDiscoveredNotAssumed) {
  TempDir dir;
  const auto root = copy_fixture("odroid-xu3-vendor", dir.path());
  const auto drivers = root / "sys/bus/i2c/drivers/INA231";
  std::filesystem::rename(drivers / "3-0040", drivers / "0-0040");  // RedCarrottt's boards
  auto r = discover_sensors(root, {{"A15", "ina231-vendor", 0x40, "", "", 0}});
  ASSERT_EQ(r.sensors.size(), 1u);
  EXPECT_EQ(r.sensors[0].location, "/sys/bus/i2c/drivers/INA231/0-0040");
}

TEST(Ina231Hwmon, MatchesOnI2cAddressWhateverTheHwmonNumber) {
  TempDir dir;
  const auto root = copy_fixture("odroid-xu3-mainline", dir.path());
  auto r = discover_sensors(root, {{"A7", "ina231-hwmon", 0x45, "", "", 0}, {"MEM", "ina231-hwmon", 0x41, "", "", 0}});
  ASSERT_EQ(r.sensors.size(), 2u);
  EXPECT_EQ(by_rail(r, "A7").location, "/sys/bus/i2c/devices/0-0045/hwmon/hwmon4");
  EXPECT_DOUBLE_EQ(by_rail(r, "A7").period_s, 0.004);                  // update_interval 4 ms
  EXPECT_NEAR(read_once(r.sensors[0]), 0.142380, 1e-12);                // 142380 uW
  EXPECT_NEAR(read_once(r.sensors[1]), 0.213451, 1e-12);
}

TEST(Ina3221xIio, JetPack4RailsByNameAcrossDevices) {
  TempDir dir;
  const auto root = copy_fixture("jetson-tx2-jp4", dir.path());
  auto r = discover_sensors(root, {{"VDD_IN", "ina3221x-iio", 0x41, "", "", 0.0066},
                                   {"VDD_SYS_GPU", "ina3221x-iio", 0x40, "", "", 0.0066},
                                   {"VDD_MISSING", "ina3221x-iio", 0x40, "", "", 0.0066}});
  ASSERT_EQ(r.sensors.size(), 2u);
  EXPECT_EQ(by_rail(r, "VDD_IN").location, "/sys/bus/i2c/drivers/ina3221x/0-0041/iio:device1 channel 0");
  EXPECT_NEAR(read_once(r.sensors[0]), 2.698, 1e-12);  // mW -> W
  ASSERT_EQ(r.missing.size(), 1u);
  EXPECT_NE(r.missing[0].find("VDD_MISSING"), std::string::npos);
}

TEST(Ina3221Hwmon, JetPack5PowerIsVoltageTimesCurrentAndNcIsSkipped) {
  TempDir dir;
  const auto root = copy_fixture("jetson-agx-orin-jp6", dir.path());
  auto r = discover_sensors(root, {{"VDDQ_VDD2_1V8AO", "ina3221-hwmon", 0x41, "", "", 0},
                                   {"VDD_CPU_CV", "ina3221-hwmon", 0x40, "", "", 0},
                                   {"NC", "ina3221-hwmon", -1, "", "", 0}});
  ASSERT_EQ(r.sensors.size(), 2u);
  EXPECT_EQ(by_rail(r, "VDDQ_VDD2_1V8AO").location, "/sys/bus/i2c/drivers/ina3221/1-0041/hwmon/hwmon2 channel 2");
  EXPECT_NEAR(read_once(r.sensors[0]), 5.080 * 0.120, 1e-12);
  EXPECT_NEAR(read_once(r.sensors[1]), 5.080 * 0.305, 1e-12);
  EXPECT_DOUBLE_EQ(r.sensors[1].period_s, 0.007);
  EXPECT_EQ(r.missing.size(), 1u);  // "NC" is never a rail
}

TEST(Powercap, PackageAndSubZonesWithWrapRange) {
  TempDir dir;
  const auto root = copy_fixture("linux-host-rapl", dir.path());
  auto r = discover_sensors(root, {{"", "powercap", -1, "", "", 0}});
  ASSERT_EQ(r.sensors.size(), 3u);
  const auto& pkg = by_rail(r, "package-0");
  EXPECT_EQ(pkg.kind, ReadingKind::energy_j);
  EXPECT_NEAR(pkg.wrap_range, 262143.328850, 1e-6);
  EXPECT_EQ(by_rail(r, "package-0/core").parent, "package-0");
  // The fixture's counter is 0.33 J below its wrap: the next read has wrapped.
  const double before = read_once(r.sensors[0]);
  write(root / "sys/class/powercap/intel-rapl:0/energy_uj", "1671150\n");  // +2.0 J across the wrap
  const double after = read_once(r.sensors[0]);
  std::vector<Sample> s{{0, before}, {1'000'000'000, after}};
  auto c = EnergyCurve::build(s, Reconstruction::counter, pkg.period_s, pkg.wrap_range);
  EXPECT_NEAR(c.energy_between(0, 1'000'000'000), 2.0, 3e-3);  // 0.5 ms of extrapolation
}

TEST(Discovery, MissingDriverSaysWhy) {
  TempDir dir;
  const auto root = copy_fixture("odroid-xu4", dir.path());
  auto r = discover_sensors(root, {{"A15", "ina231-vendor", 0x40, "", "", 0}, {"A15", "ina231-hwmon", 0x40, "", "", 0}});
  EXPECT_TRUE(r.sensors.empty());
  ASSERT_EQ(r.missing.size(), 1u);
  EXPECT_NE(r.missing[0].find("INA231"), std::string::npos) << r.missing[0];
  EXPECT_NE(r.missing[0].find("hwmon"), std::string::npos) << r.missing[0];
}

// A held file keeps answering with its last contents after it is deleted: the reader must tell
// from the link count that the rail is gone (sysfs fails the read itself, a fixture does not).
TEST(HeldFile, ReportsAFileDeletedWhileHeldAsVanished) {
  TempDir dir;
  const auto root = copy_fixture("odroid-xu3-mainline", dir.path());
  auto r = discover_sensors(root, {{"A15", "ina231-hwmon", 0x40, "", "", 0}});
  ASSERT_EQ(r.sensors.size(), 1u);
  EXPECT_NEAR(read_once(r.sensors[0]), 1.234567, 1e-12);
  std::filesystem::remove_all(under_root(root, r.sensors[0].location));
  double v = 0;
  EXPECT_EQ(r.sensors[0].reader->read(v), ReadStatus::vanished);
}
