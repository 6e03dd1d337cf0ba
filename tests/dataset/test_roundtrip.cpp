// Every sensor type x compression x read mode: what goes in comes out, bit for bit, with
// all sensor parameters, and uncompressed mmap reads are zero-copy.
#include <gtest/gtest.h>

#include <tuple>

#include "runner/dataset/container.h"
#include "runner/dataset/testing/sample_sequence.h"
#include "tests/support/test_support.h"

namespace ds = slamperf::dataset;
namespace dt = slamperf::dataset::testing;

namespace {

using Param = std::tuple<ds::SensorType, ds::Compression, ds::ReadMode>;

void expect_same_sensor(const ds::SensorDesc& a, const ds::SensorDesc& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.rate_hz, b.rate_hz);
  EXPECT_EQ(a.T_body_sensor, b.T_body_sensor);
  EXPECT_EQ(a.camera.width, b.camera.width);
  EXPECT_EQ(a.camera.height, b.camera.height);
  EXPECT_EQ(a.camera.pixel_format, b.camera.pixel_format);
  EXPECT_EQ(a.camera.fx, b.camera.fx);
  EXPECT_EQ(a.camera.fy, b.camera.fy);
  EXPECT_EQ(a.camera.cx, b.camera.cx);
  EXPECT_EQ(a.camera.cy, b.camera.cy);
  EXPECT_EQ(a.camera.distortion, b.camera.distortion);
  EXPECT_EQ(a.camera.distortion_coeffs, b.camera.distortion_coeffs);
  EXPECT_EQ(a.camera.depth_scale, b.camera.depth_scale);
  EXPECT_EQ(a.imu.gyro_noise_density, b.imu.gyro_noise_density);
  EXPECT_EQ(a.imu.gyro_random_walk, b.imu.gyro_random_walk);
  EXPECT_EQ(a.imu.accel_noise_density, b.imu.accel_noise_density);
  EXPECT_EQ(a.imu.accel_random_walk, b.imu.accel_random_walk);
}

class RoundTrip : public ::testing::TestWithParam<Param> {};

TEST_P(RoundTrip, FramesAndSensorsComeBackExactly) {
  const auto [type, codec, mode] = GetParam();
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.types = {type};
  spec.frames = 4;
  spec.writer.compression = codec;
  const auto written = dt::write_sample(dir / "seq.spseq", spec);
  ASSERT_EQ(written.size(), 1u);
  const auto& expected_sensor = written[0];

  auto c = ds::Container::open(dir / "seq.spseq", mode);
  EXPECT_EQ(c.format_version(), 1u);
  EXPECT_EQ(c.mode(), mode);
  ASSERT_EQ(c.sensors().size(), 1u);
  expect_same_sensor(c.sensors()[0], expected_sensor);
  ASSERT_NE(c.find_sensor(type), nullptr);
  EXPECT_EQ(c.find_sensor(type, 1), nullptr);
  EXPECT_EQ(c.metadata().at(0), (std::pair<std::string, std::string>("source", "slamperf sample sequence")));

  const int frames = type == ds::SensorType::GtPointCloud ? 1 : 4;
  ASSERT_EQ(c.frame_count(), static_cast<size_t>(frames));
  ASSERT_EQ(c.frames_of(0).size(), static_cast<size_t>(frames));
  std::vector<uint8_t> scratch;
  for (int k = 0; k < frames; ++k) {
    const auto& e = c.frame(static_cast<size_t>(k));
    const int64_t t = type == ds::SensorType::GtPointCloud ? 0 : dt::sample_timestamp(0, k);
    EXPECT_EQ(e.timestamp_ns, t);
    EXPECT_EQ(c.frames_of(0)[static_cast<size_t>(k)], static_cast<uint32_t>(k));
    const auto expected = dt::sample_payload(expected_sensor, k);
    auto payload = c.read(static_cast<size_t>(k), scratch);
    ASSERT_EQ(payload.size(), expected.size());
    EXPECT_TRUE(std::equal(payload.begin(), payload.end(), expected.begin())) << "frame " << k;
    auto unchecked = c.read_unchecked(static_cast<size_t>(k), scratch);
    EXPECT_TRUE(std::equal(unchecked.begin(), unchecked.end(), expected.begin()));
    // Images and point clouds are stored compressed when asked; IMU and poses never.
    const bool small = type == ds::SensorType::Imu || type == ds::SensorType::Accelerometer ||
                       type == ds::SensorType::GtTrajectory;
    EXPECT_EQ(e.compression, small ? ds::Compression::None : codec);
    EXPECT_EQ(e.raw_size, expected.size());
    if (e.compression != ds::Compression::None) {
      EXPECT_LT(e.stored_size, e.raw_size);
    }
  }
  for (const auto& check : ds::validate(c)) EXPECT_TRUE(check.ok) << check.name << ": " << check.detail;
}

std::string param_name(const ::testing::TestParamInfo<Param>& info) {
  std::string n = std::string(ds::to_string(std::get<0>(info.param))) + "_" + ds::to_string(std::get<1>(info.param)) +
                  (std::get<2>(info.param) == ds::ReadMode::Mmap ? "_mmap" : "_stream");
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(AllSensorsCodecsModes, RoundTrip,
                         ::testing::Combine(::testing::ValuesIn(dt::kAllSensorTypes),
                                            ::testing::Values(ds::Compression::None, ds::Compression::Lz4,
                                                              ds::Compression::Zstd),
                                            ::testing::Values(ds::ReadMode::Mmap, ds::ReadMode::Stream)),
                         param_name);
// Added after the first six types (code 6), outside kAllSensorTypes whose sample files other
// tests count.
INSTANTIATE_TEST_SUITE_P(AccelerometerCodecsModes, RoundTrip,
                         ::testing::Combine(::testing::Values(ds::SensorType::Accelerometer),
                                            ::testing::Values(ds::Compression::None, ds::Compression::Lz4,
                                                              ds::Compression::Zstd),
                                            ::testing::Values(ds::ReadMode::Mmap, ds::ReadMode::Stream)),
                         param_name);

TEST(Container, MixedSensorsAreSortedByTimeThenSensorWithPerSensorLists) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.frames = 5;
  const auto sensors = dt::write_sample(dir / "all.spseq", spec);
  auto c = ds::Container::open(dir / "all.spseq");
  ASSERT_EQ(c.sensors().size(), 6u);
  EXPECT_EQ(c.frame_count(), 5u * 5 + 1);
  for (size_t i = 1; i < c.frame_count(); ++i) {
    const auto& a = c.frame(i - 1);
    const auto& b = c.frame(i);
    EXPECT_TRUE(a.timestamp_ns < b.timestamp_ns || (a.timestamp_ns == b.timestamp_ns && a.sensor_id < b.sensor_id));
  }
  EXPECT_EQ(c.frame(0).sensor_id, sensors[5].id);  // the point cloud at t = 0 comes first
  for (const auto& s : sensors) {
    auto list = c.frames_of(s.id);
    EXPECT_EQ(list.size(), s.type == ds::SensorType::GtPointCloud ? 1u : 5u);
    for (uint32_t i : list) EXPECT_EQ(c.frame(i).sensor_id, s.id);
  }
  EXPECT_TRUE(c.frames_of(99).empty());
  const auto gt = c.ground_truth();
  ASSERT_EQ(gt.size(), 5u);
  EXPECT_EQ(gt[2].first, dt::sample_timestamp(sensors[4].id, 2));
  EXPECT_DOUBLE_EQ(gt[2].second.t[0], 0.2);
}

TEST(Container, StereoGreyCamerasAreFoundByOrdinal) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.types = {ds::SensorType::Grey, ds::SensorType::Grey, ds::SensorType::Imu};
  dt::write_sample(dir / "stereo.spseq", spec);
  auto c = ds::Container::open(dir / "stereo.spseq");
  ASSERT_NE(c.find_sensor(ds::SensorType::Grey, 0), nullptr);
  ASSERT_NE(c.find_sensor(ds::SensorType::Grey, 1), nullptr);
  EXPECT_EQ(c.find_sensor(ds::SensorType::Grey, 1)->id, 1);
  EXPECT_EQ(c.find_sensor(ds::SensorType::Grey, 2), nullptr);
  EXPECT_TRUE(c.ground_truth().empty());
}

TEST(Container, UncompressedMmapReadIsZeroCopyIntoTheMapping) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.types = {ds::SensorType::Depth};
  dt::write_sample(dir / "d.spseq", spec);
  auto c = ds::Container::open(dir / "d.spseq", ds::ReadMode::Mmap);
  std::vector<uint8_t> scratch;
  auto first = c.read(0, scratch);
  auto second = c.read(1, scratch);
  EXPECT_TRUE(scratch.empty());  // nothing was copied
  // Payloads lie at their file offsets inside one mapping; records are 8-byte aligned.
  EXPECT_EQ(second.data() - first.data(),
            static_cast<std::ptrdiff_t>(c.frame(1).offset - c.frame(0).offset));
  EXPECT_EQ(reinterpret_cast<uintptr_t>(first.data()) % 8, 0u);
  // Stream mode copies into the caller's buffer instead.
  auto s = ds::Container::open(dir / "d.spseq", ds::ReadMode::Stream);
  auto streamed = s.read(0, scratch);
  EXPECT_EQ(streamed.data(), scratch.data());
}

TEST(Container, RecognisedByMagicWhateverTheName) {
  slamperf::test::TempDir dir;
  dt::write_sample(dir / "sequence.dat.bak");
  EXPECT_TRUE(ds::Container::is_container(dir / "sequence.dat.bak"));
  EXPECT_EQ(ds::Container::open(dir / "sequence.dat.bak").sensors().size(), 6u);
  dt::write_bytes(dir / "fake.spseq", {'P', 'K', 3, 4, 0, 0, 0, 0, 0, 0});
  EXPECT_FALSE(ds::Container::is_container(dir / "fake.spseq"));
  EXPECT_FALSE(ds::Container::is_container(dir / "missing.spseq"));
}

TEST(Container, OpenBufferMatchesOpenFile) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.writer.compression = ds::Compression::Lz4;
  dt::write_sample(dir / "a.spseq", spec);
  auto file = ds::Container::open(dir / "a.spseq");
  auto mem = ds::Container::open_buffer(dt::read_bytes(dir / "a.spseq"), "memory");
  ASSERT_EQ(mem.frame_count(), file.frame_count());
  std::vector<uint8_t> s1, s2;
  for (size_t i = 0; i < mem.frame_count(); ++i) {
    auto a = file.read(i, s1);
    auto b = mem.read(i, s2);
    EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()));
  }
}

TEST(Container, MovedContainerKeepsWorking) {
  slamperf::test::TempDir dir;
  dt::write_sample(dir / "m.spseq");
  auto a = ds::Container::open(dir / "m.spseq");
  ds::Container b = std::move(a);
  std::vector<uint8_t> scratch;
  EXPECT_EQ(b.read(1, scratch).size(), b.frame(1).raw_size);
}

TEST(Container, EmptyContainerIsValid) {
  slamperf::test::TempDir dir;
  { ds::ContainerWriter w(dir / "empty.spseq"); w.finish(); }
  auto c = ds::Container::open(dir / "empty.spseq");
  EXPECT_EQ(c.frame_count(), 0u);
  EXPECT_TRUE(c.sensors().empty());
  for (const auto& check : ds::validate(c)) EXPECT_TRUE(check.ok) << check.name << ": " << check.detail;
}

}  // namespace
