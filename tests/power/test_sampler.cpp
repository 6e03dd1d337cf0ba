// The sampler thread: rate, timestamps on CLOCK_MONOTONIC, raw CSV, and rails that vanish or
// return garbage mid-run (marked invalid; the others keep going).
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <thread>

#include "power/sampler/power_sampler.h"
#include "power/sensor/discovery.h"
#include "runner/common/error.h"
#include "tests/power/power_fixtures.h"
#include "tests/support/test_support.h"

using namespace slamperf::power;

namespace {

// Returns a fixed value until `fail_after` reads, then an error (device gone) or garbage.
class ScriptedReader final : public RailReader {
 public:
  ScriptedReader(double value, int fail_after, ReadStatus failure)
      : value_(value), fail_after_(fail_after), failure_(failure) {}
  ReadStatus read(double& v) override {
    if (fail_after_ >= 0 && reads_++ >= fail_after_) return failure_;
    v = value_;
    return ReadStatus::ok;
  }

 private:
  double value_;
  int fail_after_;
  ReadStatus failure_;
  int reads_ = 0;
};

RailSensor scripted(const std::string& rail, double value, int fail_after, ReadStatus failure, double period) {
  RailSensor s;
  s.rail = rail;
  s.driver = "fake";
  s.period_s = period;
  s.reader = std::make_unique<ScriptedReader>(value, fail_after, failure);
  return s;
}

}  // namespace

TEST(PowerSampler, VanishedRailIsMarkedInvalidAndTheOthersContinue) {
  std::vector<RailSensor> sensors;
  sensors.push_back(scripted("A15", 2.0, -1, ReadStatus::ok, 0.01));
  sensors.push_back(scripted("GPU", 0.5, 20, ReadStatus::error, 0.01));
  PowerSampler sampler(std::move(sensors), 200);
  sampler.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  sampler.stop();
  auto series = sampler.snapshot();
  ASSERT_EQ(series.size(), 2u);
  EXPECT_GT(series[0].samples.size(), 30u);
  EXPECT_EQ(series[0].invalid_since_ns, std::numeric_limits<int64_t>::max());
  EXPECT_EQ(series[1].samples.size(), 20u);
  EXPECT_EQ(series[1].invalid_since_ns, series[1].samples.back().t_ns);
  EXPECT_NE(series[1].invalid_reason.find("vanished"), std::string::npos);
  for (size_t i = 1; i < series[0].samples.size(); ++i)
    EXPECT_GT(series[0].samples[i].t_ns, series[0].samples[i - 1].t_ns);
}

TEST(PowerSampler, OccasionalGarbageIsSkippedPersistentGarbageInvalidates) {
  std::vector<RailSensor> sensors;
  sensors.push_back(scripted("MEM", 0.2, 10, ReadStatus::garbage, 0.01));  // garbage for > 1 s
  PowerSampler sampler(std::move(sensors), 200);
  sampler.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(1300));
  sampler.stop();
  auto series = sampler.snapshot();
  EXPECT_EQ(series[0].samples.size(), 10u);
  EXPECT_NE(series[0].invalid_since_ns, std::numeric_limits<int64_t>::max());
  EXPECT_EQ(series[0].invalid_reason, "garbage values only");
  EXPECT_GT(sampler.garbage_reads(), 50u);
}

// The rail's files are deleted while the sampler holds them open (a driver unbound mid-run):
// that rail is invalid from its last sample on, the other keeps being sampled.
TEST(PowerSampler, RailWhoseFileIsDeletedMidRunIsInvalidFromThenOn) {
  slamperf::test::TempDir dir;
  const auto root = slamperf::test::copy_fixture("odroid-xu3-mainline", dir.path());
  auto found = discover_sensors(root, {{"A15", "ina231-hwmon", 0x40, "", "", 0}, {"GPU", "ina231-hwmon", 0x44, "", "", 0}});
  ASSERT_EQ(found.sensors.size(), 2u);
  ASSERT_EQ(found.sensors[1].rail, "GPU");
  const auto gpu_dir = under_root(root, found.sensors[1].location);
  PowerSampler sampler(std::move(found.sensors), 500);
  sampler.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::filesystem::remove_all(gpu_dir);
  const int64_t removed_ns = monotonic_ns();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  sampler.stop();
  const auto series = sampler.snapshot();
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0].invalid_since_ns, std::numeric_limits<int64_t>::max());
  ASSERT_FALSE(series[0].samples.empty());
  EXPECT_GT(series[0].samples.back().t_ns, removed_ns + 50'000'000);  // A15 still sampled
  ASSERT_FALSE(series[1].samples.empty());
  EXPECT_LE(series[1].samples.back().t_ns, removed_ns);  // nothing after the deletion
  EXPECT_EQ(series[1].invalid_since_ns, series[1].samples.back().t_ns);
  EXPECT_NE(series[1].invalid_reason.find("removed"), std::string::npos) << series[1].invalid_reason;
}

TEST(PowerSampler, SamplesFixtureFilesAndWritesRawCsv) {
  slamperf::test::TempDir dir;
  const auto root = slamperf::test::copy_fixture("odroid-xu3-mainline", dir.path());
  auto found = discover_sensors(root, {{"A15", "ina231-hwmon", 0x40, "", "", 0}, {"GPU", "ina231-hwmon", 0x44, "", "", 0}});
  ASSERT_EQ(found.sensors.size(), 2u);
  const int64_t t0 = monotonic_ns();
  PowerSampler sampler(std::move(found.sensors), 500);
  sampler.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  sampler.stop();
  const int64_t t1 = monotonic_ns();
  auto series = sampler.snapshot();
  ASSERT_FALSE(series[0].samples.empty());
  EXPECT_GE(series[0].samples.front().t_ns, t0);  // same clock as the frames
  EXPECT_LE(series[0].samples.back().t_ns, t1);
  EXPECT_DOUBLE_EQ(series[0].samples.front().value, 1.234567);
  EXPECT_GT(sampler.achieved_rate_hz(), 250);
  sampler.write_csv(dir / "power.csv");
  const auto csv = slamperf::test::read_file(dir / "power.csv");
  EXPECT_EQ(csv.rfind("t_ns,rail,value,unit\n", 0), 0u);
  EXPECT_NE(csv.find(",A15,1.234567,W\n"), std::string::npos);
  EXPECT_NE(csv.find(",GPU,0.087625,W\n"), std::string::npos);
}

TEST(PowerSampler, AFailedCsvWriteNamesTheFileAndTheReason) {
  slamperf::test::TempDir dir;
  std::vector<RailSensor> sensors;
  sensors.push_back(scripted("A15", 1.5, -1, ReadStatus::ok, 0.01));
  PowerSampler sampler(std::move(sensors), 200);
  sampler.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  sampler.stop();
  // A file where the folder should be: the write cannot even start (on a full disk it would fail
  // mid-way; both go through the same checked path).
  { std::ofstream(dir / "not-a-folder") << "x"; }
  try {
    sampler.write_csv(dir / "not-a-folder" / "power.csv");
    FAIL() << "write_csv succeeded";
  } catch (const slamperf::UserError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not-a-folder/power.csv"), std::string::npos) << what;
    EXPECT_NE(what.find(std::strerror(ENOTDIR)), std::string::npos) << what;
  }
}
