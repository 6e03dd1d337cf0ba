// The writer refuses what the reader would refuse, and never leaves a complete-looking file
// behind: output goes to "<path>.partial" until finish().
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "runner/common/error.h"
#include "runner/dataset/container.h"
#include "runner/dataset/testing/sample_sequence.h"
#include "tests/support/test_support.h"

namespace ds = slamperf::dataset;
namespace dt = slamperf::dataset::testing;
namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const slamperf::UserError& e) {
    return e.what();
  }
  return "";
}

TEST(Writer, WritesPartialFileAndRenamesOnFinish) {
  slamperf::test::TempDir dir;
  const fs::path path = dir / "seq.spseq";
  ds::ContainerWriter w(path);
  auto id = w.add_sensor(dt::sample_sensor(ds::SensorType::Imu));
  w.add_frame(id, 10, dt::sample_payload(dt::sample_sensor(ds::SensorType::Imu), 0));
  EXPECT_TRUE(fs::exists(dir / "seq.spseq.partial"));
  EXPECT_FALSE(fs::exists(path));
  w.finish();
  EXPECT_FALSE(fs::exists(dir / "seq.spseq.partial"));
  EXPECT_EQ(ds::Container::open(path).frame_count(), 1u);
}

TEST(Writer, AbandonedWriterRemovesThePartialFile) {
  slamperf::test::TempDir dir;
  {
    ds::ContainerWriter w(dir / "seq.spseq");
    w.add_sensor(dt::sample_sensor(ds::SensorType::Rgb));
    EXPECT_TRUE(fs::exists(dir / "seq.spseq.partial"));
  }
  EXPECT_FALSE(fs::exists(dir / "seq.spseq.partial"));
  EXPECT_FALSE(fs::exists(dir / "seq.spseq"));
}

TEST(Writer, RefusesWrongPayloadSize) {
  slamperf::test::TempDir dir;
  ds::ContainerWriter w(dir / "a.spseq");
  auto sensor = dt::sample_sensor(ds::SensorType::Depth, 4, 3);
  auto id = w.add_sensor(sensor);
  std::vector<uint8_t> payload(4 * 3 * 2 - 1);
  EXPECT_THAT(error_of([&] { w.add_frame(id, 1, payload); }),
              HasSubstr("payload of 23 bytes for sensor 'depth0', expected 24 bytes (4x3 depth-u16)"));
  auto cloud = w.add_sensor(dt::sample_sensor(ds::SensorType::GtPointCloud));
  EXPECT_THAT(error_of([&] { w.add_frame(cloud, 0, std::vector<uint8_t>(13)); }), HasSubstr("not a multiple of 12"));
}

TEST(Writer, RefusesNonIncreasingTimestampsPerSensorButAllowsInterleaving) {
  slamperf::test::TempDir dir;
  ds::ContainerWriter w(dir / "a.spseq");
  auto imu = dt::sample_sensor(ds::SensorType::Imu);
  auto a = w.add_sensor(imu);
  auto b = w.add_sensor(imu);
  auto payload = dt::sample_payload(imu, 0);
  w.add_frame(a, 100, payload);
  w.add_frame(b, 50, payload);  // another sensor may be behind
  EXPECT_THAT(error_of([&] { w.add_frame(a, 100, payload); }), HasSubstr("timestamp 100 ns is not after the previous one (100 ns)"));
  EXPECT_THAT(error_of([&] { w.add_frame(a, 99, payload); }), HasSubstr("not after"));
  w.add_frame(a, 101, payload);
  w.finish();
  auto c = ds::Container::open(dir / "a.spseq");
  ASSERT_EQ(c.frame_count(), 3u);
  EXPECT_EQ(c.frame(0).timestamp_ns, 50);  // index sorted although written out of order
  for (const auto& check : ds::validate(c)) EXPECT_TRUE(check.ok) << check.name << ": " << check.detail;
}

TEST(Writer, RefusesBadSensorsAndMisuse) {
  slamperf::test::TempDir dir;
  ds::ContainerWriter w(dir / "a.spseq");
  auto depth = dt::sample_sensor(ds::SensorType::Depth);
  depth.camera.depth_scale = 0;
  EXPECT_THAT(error_of([&] { w.add_sensor(depth); }), HasSubstr("depth_scale (raw units per metre) must be > 0"));
  auto rgb = dt::sample_sensor(ds::SensorType::Rgb);
  rgb.camera.pixel_format = ds::PixelFormat::Grey8;
  EXPECT_THAT(error_of([&] { w.add_sensor(rgb); }), HasSubstr("pixel format grey8 does not fit a rgb camera"));
  auto unnamed = dt::sample_sensor(ds::SensorType::Imu);
  unnamed.name.clear();
  EXPECT_THAT(error_of([&] { w.add_sensor(unnamed); }), HasSubstr("name must have"));
  EXPECT_THAT(error_of([&] { w.add_frame(7, 0, {}); }), HasSubstr("no sensor with id 7"));
  auto imu = dt::sample_sensor(ds::SensorType::Imu);
  auto id = w.add_sensor(imu);
  w.add_frame(id, 1, dt::sample_payload(imu, 0));
  EXPECT_THAT(error_of([&] { w.add_sensor(imu); }), HasSubstr("after the first frame"));
}

TEST(Writer, UnwritableDestinationIsAUserError) {
  EXPECT_THAT(error_of([] { ds::ContainerWriter w("/nonexistent-dir/x.spseq"); }),
              HasSubstr("/nonexistent-dir/x.spseq.partial: cannot create"));
  ds::WriterOptions bad;
  bad.compression = ds::Compression::Zstd;
  bad.level = 500;
  slamperf::test::TempDir dir;
  EXPECT_THAT(error_of([&] { ds::ContainerWriter w(dir / "x.spseq", bad); }), HasSubstr("zstd: compression level 500"));
}

TEST(Writer, MetadataKeysAreUniqueLastValueWins) {
  slamperf::test::TempDir dir;
  {
    ds::ContainerWriter w(dir / "m.spseq");
    w.set_metadata("converter", "a");
    w.set_metadata("source", "tum");
    w.set_metadata("converter", "b");
    w.finish();
  }
  auto c = ds::Container::open(dir / "m.spseq");
  ASSERT_EQ(c.metadata().size(), 2u);
  EXPECT_EQ(c.metadata()[0], (std::pair<std::string, std::string>("converter", "b")));
}

}  // namespace
