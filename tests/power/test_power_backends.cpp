// One conformance test for every power back-end of the table (power/sensor/sensor_backend.h),
// run over every fixture tree in boards/fixtures with every rule the built-in board profiles
// give that back-end: what a RailSensor says about itself, probing vs opening, readings in
// watts or joules, the simulator's writes read back, vanished files and empty trees.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "boards/profile/board_profile.h"
#include "power/sensor/discovery.h"
#include "runner/common/error.h"
#include "tests/power/power_fixtures.h"
#include "tests/support/test_support.h"

namespace slamperf::power {

// Test names and failures show the driver, not the struct's bytes.
void PrintTo(const SensorBackend& backend, std::ostream* os) { *os << backend.driver; }

namespace {

namespace fs = std::filesystem;

// A fixture tree together with the rules of this back-end that find something in it.
struct FixtureRules {
  std::string fixture;
  std::vector<SensorRule> rules;
};

std::vector<SensorRule> rules_of(const SensorBackend& backend) {
  std::vector<SensorRule> out;
  for (const auto& profile : boards::builtin_profiles())
    for (const auto& rule : profile.sensor_rules())
      if (rule.driver == backend.driver) out.push_back(rule);
  return out;
}

std::vector<std::string> fixture_names() {
  std::vector<std::string> names;
  for (const auto& dir : sorted_entries(test::fixture("")))
    if (fs::is_directory(dir)) names.push_back(dir.filename().string());
  return names;
}

std::vector<RailSensor> find_all(const SensorBackend& backend, const fs::path& root,
                                 const std::vector<SensorRule>& rules, bool open) {
  std::vector<RailSensor> out;
  for (const auto& rule : rules) {
    std::string why;
    backend.find(root, rule, open, out, why);
  }
  return out;
}

std::string channel_of(const RailSensor& s) {
  auto at = s.location.find(" channel ");
  return at == std::string::npos ? "" : s.location.substr(at + 9);
}

fs::path dir_of(const fs::path& root, const RailSensor& s) {
  return under_root(root, s.location.substr(0, s.location.find(" channel ")));
}

class BackendConformance : public ::testing::TestWithParam<SensorBackend> {
 protected:
  void SetUp() override {
    if (!fs::is_directory(test::fixture(""))) GTEST_SKIP() << "no boards/fixtures under SLAMPERF_SOURCE_DIR";
    const auto rules = rules_of(GetParam());
    for (const auto& name : fixture_names()) {
      FixtureRules f{name, {}};
      for (const auto& rule : rules)
        if (!find_all(GetParam(), test::fixture(name), {rule}, false).empty()) f.rules.push_back(rule);
      if (!f.rules.empty()) cases_.push_back(f);
    }
  }
  std::vector<FixtureRules> cases_;
  test::TempDir tmp_;
};

TEST_P(BackendConformance, IsNamedOnceAndFoundInSomeFixture) {
  int named = 0;
  for (const auto& b : sensor_backends()) named += b.driver == GetParam().driver;
  EXPECT_EQ(named, 1);
  EXPECT_EQ(find_sensor_backend(GetParam().driver), &*std::find_if(
      sensor_backends().begin(), sensor_backends().end(),
      [](const SensorBackend& b) { return b.driver == GetParam().driver; }));
  EXPECT_FALSE(cases_.empty()) << GetParam().driver
                               << ": no boards/fixtures tree has its sensors; add the board's sysfs tree";
}

TEST_P(BackendConformance, SensorsDescribeThemselves) {
  for (const auto& c : cases_) {
    const fs::path root = test::fixture(c.fixture);
    for (const auto& s : find_all(GetParam(), root, c.rules, false)) {
      SCOPED_TRACE(c.fixture + " " + s.rail);
      EXPECT_FALSE(s.rail.empty());
      EXPECT_EQ(s.driver, GetParam().driver);
      EXPECT_EQ(s.location.rfind("/sys/", 0), 0u) << s.location;
      EXPECT_TRUE(fs::is_directory(dir_of(root, s))) << s.location;
      EXPECT_NE(s.parent, s.rail);
      EXPECT_GT(s.period_s, 0);
      EXPECT_LT(s.period_s, 10);
      const bool counter = s.kind == ReadingKind::energy_j;
      EXPECT_EQ(counter, s.reconstruction == Reconstruction::counter);
      EXPECT_GE(s.wrap_range, 0);
      if (!counter) {
        EXPECT_EQ(s.wrap_range, 0);
      }
      EXPECT_EQ(s.reader, nullptr) << "probing holds no file open";
    }
  }
}

TEST_P(BackendConformance, OpeningFindsWhatProbingFoundAndReadsValidValues) {
  for (const auto& c : cases_) {
    SCOPED_TRACE(c.fixture);
    const fs::path root = test::copy_fixture(c.fixture, tmp_.path());
    const auto probed = find_all(GetParam(), root, c.rules, false);
    const auto opened = find_all(GetParam(), root, c.rules, true);
    ASSERT_EQ(opened.size(), probed.size());
    for (size_t i = 0; i < opened.size(); ++i) {
      const auto& s = opened[i];
      SCOPED_TRACE(s.rail);
      EXPECT_EQ(s.rail, probed[i].rail);
      EXPECT_EQ(s.location, probed[i].location);
      EXPECT_EQ(s.kind, probed[i].kind);
      ASSERT_NE(s.reader, nullptr);
      double first = -1, second = -1;
      ASSERT_EQ(s.reader->read(first), ReadStatus::ok);
      ASSERT_EQ(s.reader->read(second), ReadStatus::ok);
      EXPECT_TRUE(std::isfinite(first));
      EXPECT_GE(first, 0);
      if (s.kind == ReadingKind::power_w) {
        EXPECT_LT(first, 500) << "watts, not milli- or microwatts";
        EXPECT_EQ(second, first) << "an unchanged file reads the same";
      } else {
        EXPECT_GE(second, first) << "a counter never runs backwards between refreshes";
        if (s.wrap_range > 0) {
          EXPECT_LE(first, s.wrap_range);
        }
      }
    }
  }
}

TEST_P(BackendConformance, ReadsBackWhatTheSimulatorPublishes) {
  if (!GetParam().publish) GTEST_SKIP() << GetParam().driver << " has no simulated files";
  for (const auto& c : cases_) {
    SCOPED_TRACE(c.fixture);
    const fs::path root = test::copy_fixture(c.fixture, tmp_.path());
    for (auto& s : find_all(GetParam(), root, c.rules, true)) {
      SCOPED_TRACE(s.rail);
      double before = 0;
      ASSERT_EQ(s.reader->read(before), ReadStatus::ok);
      GetParam().publish(dir_of(root, s), channel_of(s), {1.0, 2.5, 7.25e6});
      double after = 0;
      ASSERT_EQ(s.reader->read(after), ReadStatus::ok);
      if (s.kind == ReadingKind::power_w)
        EXPECT_NEAR(after, 2.5, 0.01) << "2.5 W published";
      else
        EXPECT_NEAR(after, 7.25, 1e-6) << "7.25 J on the counter";
    }
  }
}

TEST_P(BackendConformance, ReportsFilesThatVanishWhileHeld) {
  for (const auto& c : cases_) {
    SCOPED_TRACE(c.fixture);
    const fs::path root = test::copy_fixture(c.fixture, tmp_.path());
    auto sensors = find_all(GetParam(), root, c.rules, true);
    for (const auto& s : sensors) fs::remove_all(dir_of(root, s));
    for (auto& s : sensors) {
      double value = 0;
      EXPECT_EQ(s.reader->read(value), ReadStatus::vanished) << s.rail;
    }
  }
}

TEST_P(BackendConformance, AnEmptyTreeFindsNothingAndSaysWhy) {
  const fs::path empty = tmp_.path() / "empty";
  fs::create_directories(empty / "sys");
  auto rules = rules_of(GetParam());
  rules.push_back({"", std::string(GetParam().driver), -1, "", "", 0});
  for (const auto& rule : rules) {
    std::vector<RailSensor> out;
    std::string why;
    EXPECT_EQ(GetParam().find(empty, rule, true, out, why), 0) << rule.rail;
    EXPECT_TRUE(out.empty());
    EXPECT_FALSE(why.empty()) << rule.rail << ": nothing found must say what is missing";
  }
}

std::string backend_name(const ::testing::TestParamInfo<SensorBackend>& info) {
  std::string name(info.param.driver);
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Table, BackendConformance, ::testing::ValuesIn(sensor_backends().begin(),
                                                                        sensor_backends().end()),
                         backend_name);

TEST(BackendTable, UnknownDriverIsAnErrorNamingIt) {
  EXPECT_EQ(find_sensor_backend("ina999"), nullptr);
  try {
    discover_sensors(".", {{"A15", "ina999", 0x40, "", "", 0}});
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "unknown sensor driver 'ina999' for rail A15");
  }
}

TEST(BackendTable, EveryProfileRuleNamesABackend) {
  for (const auto& profile : boards::builtin_profiles())
    for (const auto& rule : profile.sensor_rules())
      EXPECT_NE(find_sensor_backend(rule.driver), nullptr) << profile.name << ": " << rule.driver;
}

}  // namespace
}  // namespace slamperf::power
