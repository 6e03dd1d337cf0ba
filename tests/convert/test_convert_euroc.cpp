// `convert euroc` on the real EuRoC V1_01 excerpt: exact timestamps, calibration, IMU, ground
// truth, pixels, and the warning for the four cam1 images that data.csv lists but lack.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "runner/common/error.h"
#include "runner/convert/convert_directory.h"
#include "runner/convert/euroc_converter.h"
#include "runner/convert/text_table.h"
#include "tests/convert/convert_test_helpers.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::convert;
using namespace slamperf::convert::test;
using slamperf::dataset::Container;

namespace {

fs::path mav0() { return slamperf::test::shared_data() / "euroc_micro_v101/mav0"; }

class EurocConvert : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (slamperf::test::shared_data().empty() || !fs::exists(mav0())) return;
    tmp_ = new slamperf::test::TempDir();
    ConvertOptions o = collecting_options(warnings_);
    o.decode_threads = 2;
    summary_ = convert_euroc(mav0(), tmp_->path() / "v101.spseq", o);
  }
  static void TearDownTestSuite() {
    delete tmp_;
    tmp_ = nullptr;
  }
  void SetUp() override { SLAMPERF_REQUIRE_SHARED_DATA("euroc_micro_v101"); }
  static Container open() { return Container::open(tmp_->path() / "v101.spseq"); }

  static inline slamperf::test::TempDir* tmp_ = nullptr;
  static inline std::vector<std::string> warnings_;
  static inline ConvertSummary summary_;
};

}  // namespace

TEST_F(EurocConvert, CameraTimestampsAreTheCsvNanosecondsExactly) {
  Container c = open();
  for (const char* cam : {"cam0", "cam1"}) {
    std::vector<int64_t> expected;
    for (const auto& row : read_text_table(mav0() / cam / "data.csv", FieldSeparator::Comma))
      if (fs::exists(mav0() / cam / "data" / row.fields[1])) expected.push_back(std::stoll(row.fields[0]));
    EXPECT_EQ(timestamps_of(c, cam), expected) << cam;
  }
  EXPECT_EQ(timestamps_of(c, "cam0").size(), 95u);
  EXPECT_EQ(timestamps_of(c, "cam0").front(), 1403715273262142976);
  EXPECT_EQ(timestamps_of(c, "cam1").size(), 95u);
}

TEST_F(EurocConvert, MissingCam1ImagesAreOneWarningWithTheCount) {
  ASSERT_EQ(warnings_.size(), 1u);
  EXPECT_NE(warnings_[0].find("cam1/data.csv: 4 of 99 listed images are missing"), std::string::npos) << warnings_[0];
  EXPECT_EQ(summary_.skipped_frames, 4u);
  EXPECT_EQ(summary_.frames_per_sensor.at("cam1"), 95u);
}

TEST_F(EurocConvert, IntrinsicsDistortionAndExtrinsicsFromSensorYaml) {
  Container c = open();
  const auto* cam0 = sensor_named(c, "cam0");
  ASSERT_NE(cam0, nullptr);
  EXPECT_EQ(cam0->type, slamperf::dataset::SensorType::Grey);
  EXPECT_EQ(cam0->camera.width, 752u);
  EXPECT_EQ(cam0->camera.height, 480u);
  EXPECT_EQ(cam0->camera.pixel_format, slamperf::dataset::PixelFormat::Grey8);
  EXPECT_EQ(cam0->camera.fx, 458.654);
  EXPECT_EQ(cam0->camera.fy, 457.296);
  EXPECT_EQ(cam0->camera.cx, 367.215);
  EXPECT_EQ(cam0->camera.cy, 248.375);
  EXPECT_EQ(cam0->camera.distortion, slamperf::dataset::Distortion::RadTan);
  EXPECT_EQ(cam0->camera.distortion_coeffs,
            (std::array<double, 5>{-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05, 0}));
  EXPECT_EQ(cam0->rate_hz, 20);
  const slamperf::dataset::Matrix4 T_BS_cam0 = {
      0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975,
      0.999557249008,  0.0149672133247, 0.025715529948,   -0.064676986768,
      -0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949,
      0.0, 0.0, 0.0, 1.0};
  EXPECT_EQ(cam0->T_body_sensor, T_BS_cam0);
  const auto* cam1 = sensor_named(c, "cam1");
  ASSERT_NE(cam1, nullptr);
  EXPECT_EQ(cam1->camera.fx, 457.587);  // cam1/sensor.yaml
  EXPECT_NE(cam1->T_body_sensor, T_BS_cam0);
  EXPECT_EQ(cam1->T_body_sensor[3], -0.0198435579556);
}

TEST_F(EurocConvert, ImuSamplesAndNoiseParameters) {
  Container c = open();
  const auto* imu = sensor_named(c, "imu0");
  ASSERT_NE(imu, nullptr);
  EXPECT_EQ(imu->type, slamperf::dataset::SensorType::Imu);
  EXPECT_EQ(imu->imu.gyro_noise_density, 1.6968e-04);
  EXPECT_EQ(imu->imu.gyro_random_walk, 1.9393e-05);
  EXPECT_EQ(imu->imu.accel_noise_density, 2.0000e-3);
  EXPECT_EQ(imu->imu.accel_random_walk, 3.0000e-3);
  EXPECT_EQ(imu->rate_hz, 200);
  EXPECT_EQ(imu->T_body_sensor, slamperf::dataset::kIdentity4);
  const auto stamps = timestamps_of(c, "imu0");
  ASSERT_EQ(stamps.size(), 29120u);
  EXPECT_EQ(stamps[0], 1403715273262142976);
  EXPECT_EQ(stamps[1], 1403715273267142912);
  auto bytes = payload_of(c, "imu0", 1);
  ASSERT_EQ(bytes.size(), sizeof(slamperf::dataset::ImuSample));
  slamperf::dataset::ImuSample s;
  std::memcpy(&s, bytes.data(), sizeof(s));
  EXPECT_EQ(s.gyro[0], -0.0013962634015954637);
  EXPECT_EQ(s.gyro[1], 0.019547687622336492);
  EXPECT_EQ(s.gyro[2], 0.07819075048934597);
  EXPECT_EQ(s.accel[0], 9.0793234583333327);
  EXPECT_EQ(s.accel[1], 0.122583125);
  EXPECT_EQ(s.accel[2], -3.6938381666666662);
}

TEST_F(EurocConvert, GroundTruthRowsKeptAtTheirOwnRate) {
  Container c = open();
  auto gt = c.ground_truth();
  ASSERT_EQ(gt.size(), 2895u);
  EXPECT_EQ(gt[0].first, 1403715273262142976);
  EXPECT_EQ(gt[1].first, 1403715273312143104);
  const auto& p = gt[0].second;
  EXPECT_NEAR(p.t[0], 0.878895, 1e-12);
  EXPECT_NEAR(p.t[1], 2.1834, 1e-12);
  EXPECT_NEAR(p.t[2], 0.948427, 1e-12);
  // csv order is w x y z; stored x y z w (normalised, the csv rounds to 6 digits).
  EXPECT_NEAR(p.q[0], -0.824237, 1e-5);
  EXPECT_NEAR(p.q[1], -0.106942, 1e-5);
  EXPECT_NEAR(p.q[2], -0.551702, 1e-5);
  EXPECT_NEAR(p.q[3], 0.069433, 1e-5);
}

TEST_F(EurocConvert, PixelsEqualTheSourcePngs) {
  Container c = open();
  const auto stamps = timestamps_of(c, "cam1");
  for (size_t n : {size_t{0}, size_t{47}, size_t{94}}) {
    const fs::path png = mav0() / "cam1/data" / (std::to_string(stamps[n]) + ".png");
    EXPECT_EQ(payload_of(c, "cam1", n), reference_pixels(png, slamperf::dataset::PixelFormat::Grey8)) << png;
  }
  const auto stamps0 = timestamps_of(c, "cam0");
  const fs::path png0 = mav0() / "cam0/data" / (std::to_string(stamps0[10]) + ".png");
  EXPECT_EQ(payload_of(c, "cam0", 10), reference_pixels(png0, slamperf::dataset::PixelFormat::Grey8));
}

TEST_F(EurocConvert, LayoutDetectedFromMav0OrItsParent) {
  EXPECT_EQ(detect_layout(mav0()), Layout::Euroc);
  EXPECT_EQ(detect_layout(mav0().parent_path()), Layout::Euroc);
  EXPECT_EQ(detect_layout(mav0() / "cam0"), Layout::Unknown);
}

// A small EuRoC layout built from two real frames, broken in the ways users meet.
TEST(EurocBadInput, NonMonotonicCsvUnsupportedModelAndWrongDirectory) {
  SLAMPERF_REQUIRE_SHARED_DATA("euroc_micro_v101");
  slamperf::test::TempDir tmp;
  const fs::path m = tmp / "mav0";
  fs::create_directories(m / "cam0/data");
  fs::copy_file(mav0() / "cam0/sensor.yaml", m / "cam0/sensor.yaml");
  fs::copy_file(mav0() / "cam0/data/1403715273262142976.png", m / "cam0/data/1403715273262142976.png");
  fs::copy_file(mav0() / "cam0/data/1403715273312143104.png", m / "cam0/data/1403715273312143104.png");
  write_text(m / "cam0/data.csv",
             "#timestamp [ns],filename\n1403715273312143104,1403715273312143104.png\n"
             "1403715273262142976,1403715273262142976.png\n");
  std::vector<std::string> warnings;
  auto o = collecting_options(warnings);
  EXPECT_EQ(error_of([&] { convert_euroc(m, tmp / "a.spseq", o); }),
            (m / "cam0/data.csv").string() + ":3: timestamp is not after the previous one (line 2)");
  EXPECT_FALSE(fs::exists(tmp / "a.spseq"));

  write_text(m / "cam0/data.csv", "#timestamp [ns],filename\n1403715273262142976,1403715273262142976.png\n"
                                  "1403715273312143104,1403715273312143104.png\n");
  convert_euroc(tmp.path(), tmp / "ok.spseq", o);  // the parent of mav0 works too
  EXPECT_EQ(timestamps_of(Container::open(tmp / "ok.spseq"), "cam0").size(), 2u);

  std::string yaml = slamperf::test::read_file(m / "cam0/sensor.yaml");
  yaml.replace(yaml.find("radial-tangential"), 17, "fov");
  write_text(m / "cam0/sensor.yaml", yaml);
  EXPECT_EQ(error_of([&] { convert_euroc(m, tmp / "b.spseq", o); }),
            (m / "cam0/sensor.yaml").string() + ": distortion_model: 'fov' is not supported (radial-tangential, equidistant)");

  EXPECT_EQ(error_of([&] { convert_euroc(tmp / "nowhere", tmp / "c.spseq", o); }),
            (tmp / "nowhere").string() + ": EuRoC directory not found");
  EXPECT_NE(error_of([&] { convert_euroc(m / "cam0/data", tmp / "c.spseq", o); }).find("not an EuRoC mav0 directory"),
            std::string::npos);
  EXPECT_TRUE(warnings.empty());
}
