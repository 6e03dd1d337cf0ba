// `convert tum` on a small TUM RGB-D layout built from the real frame of tum_single_frame and
// the real fr1/xyz ground truth: association, intrinsics, raw depth, ground truth, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "runner/common/error.h"
#include "runner/convert/convert_directory.h"
#include "runner/convert/tum_converter.h"
#include "tests/convert/convert_test_helpers.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::convert;
using namespace slamperf::convert::test;
using slamperf::dataset::Container;

namespace {

// rgb  r0 .700  r1 .733  r2 .766  r3 .800  r4 .900
// depth d0 .702 d1 .731  d2 .740  d3 .819  d4 .921
// Below 0.02 s: r0-d0 (.002), r1-d1 (.002), r1-d2 (.007), r3-d3 (.019). Greedy by difference:
// r0-d0, r1-d1, then r1-d2 is refused (r1 taken), r3-d3. r2 and r4 stay unpaired.
const char* kRgb[] = {"1305031098.700000", "1305031098.733000", "1305031098.766000", "1305031098.800000",
                      "1305031098.900000"};
const char* kDepth[] = {"1305031098.702000", "1305031098.731000", "1305031098.740000", "1305031098.819000",
                        "1305031098.921000"};

class TumLayout {
 public:
  explicit TumLayout(const fs::path& dir) : dir_(dir) {
    fs::create_directories(dir / "rgb");
    fs::create_directories(dir / "depth");
    std::string rgb = "# color images\n# file: 'test.bag'\n# timestamp filename\n";
    std::string depth = "# depth maps\n# file: 'test.bag'\n# timestamp filename\n";
    for (const char* t : kRgb) {
      fs::copy_file(tum_color_png(), dir / "rgb" / (std::string(t) + ".png"));
      rgb += std::string(t) + " rgb/" + t + ".png\n";
    }
    for (const char* t : kDepth) {
      fs::copy_file(tum_depth_png(), dir / "depth" / (std::string(t) + ".png"));
      depth += std::string(t) + " depth/" + t + ".png\n";
    }
    write_text(dir / "rgb.txt", rgb);
    write_text(dir / "depth.txt", depth);
    // The first 100 poses of the real fr1/xyz ground truth, with its header.
    std::ifstream in(slamperf::test::shared_data() / "tum_trajectories/freiburg1_xyz-groundtruth.txt");
    std::ofstream out(dir / "groundtruth.txt");
    std::string line;
    for (int n = 0; n < 103 && std::getline(in, line); ++n) out << line << "\n";
    write_text(dir / "accelerometer.txt",
               "# accelerometer data\n# file: 'test.bag'\n# timestamp ax ay az\n"
               "1305031098.6700 -0.0536 -9.4016 -1.8149\n1305031098.6800 -0.0402 -9.4284 -1.7880\n");
  }
  fs::path rgb(int i) const { return dir_ / "rgb" / (std::string(kRgb[i]) + ".png"); }
  fs::path depth(int i) const { return dir_ / "depth" / (std::string(kDepth[i]) + ".png"); }

 private:
  fs::path dir_;
};

}  // namespace

TEST(TumConvert, AssociationIntrinsicsDepthAndGroundTruth) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  SLAMPERF_REQUIRE_SHARED_DATA("tum_trajectories");
  slamperf::test::TempDir tmp;
  const fs::path seq = tmp / "rgbd_dataset_freiburg1_test";
  TumLayout layout(seq);
  EXPECT_EQ(detect_layout(seq), Layout::Tum);
  std::vector<std::string> warnings;
  auto summary = convert_directory(seq, tmp / "t.spseq", collecting_options(warnings));
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(summary.frames_per_sensor.at("rgb"), 3u);

  Container c = Container::open(tmp / "t.spseq");
  EXPECT_EQ(timestamps_of(c, "rgb"), (std::vector<int64_t>{1305031098700000000, 1305031098733000000, 1305031098800000000}));
  EXPECT_EQ(timestamps_of(c, "depth"), (std::vector<int64_t>{1305031098702000000, 1305031098731000000, 1305031098819000000}));

  const auto* rgb = sensor_named(c, "rgb");
  const auto* depth = sensor_named(c, "depth");
  ASSERT_TRUE(rgb && depth);
  EXPECT_EQ(rgb->camera.width, 640u);
  EXPECT_EQ(rgb->camera.height, 480u);
  EXPECT_EQ(rgb->camera.fx, 517.306408);  // fr1, from the directory name
  EXPECT_EQ(rgb->camera.fy, 516.469215);
  EXPECT_EQ(rgb->camera.cx, 318.643040);
  EXPECT_EQ(rgb->camera.cy, 255.313989);
  EXPECT_EQ(rgb->camera.distortion, slamperf::dataset::Distortion::RadTan);
  EXPECT_EQ(rgb->camera.distortion_coeffs, (std::array<double, 5>{0.262383, -0.953104, -0.005358, 0.002628, 1.163314}));
  EXPECT_EQ(depth->camera.fx, rgb->camera.fx);  // pre-registered to the colour camera
  EXPECT_EQ(depth->camera.depth_scale, 5000.0);
  EXPECT_EQ(depth->camera.pixel_format, slamperf::dataset::PixelFormat::DepthU16);

  // Raw 16-bit depth values and RGB-ordered colour, as in the source PNGs.
  const auto depth_ref = reference_pixels(layout.depth(3), slamperf::dataset::PixelFormat::DepthU16);
  EXPECT_EQ(payload_of(c, "depth", 2), depth_ref);
  uint16_t max_raw = 0;
  for (size_t k = 0; k + 1 < depth_ref.size(); k += 2) max_raw = std::max<uint16_t>(max_raw, static_cast<uint16_t>(depth_ref[k] | (depth_ref[k + 1] << 8)));
  EXPECT_GT(max_raw, 255);  // really 16-bit, not an 8-bit image widened
  EXPECT_EQ(payload_of(c, "rgb", 1), reference_pixels(layout.rgb(1), slamperf::dataset::PixelFormat::Rgb8));

  auto gt = c.ground_truth();
  ASSERT_EQ(gt.size(), 100u);
  EXPECT_EQ(gt[0].first, 1305031098665900000);
  EXPECT_NEAR(gt[0].second.t[0], 1.3563, 1e-12);
  // Normalised from 4-digit text, sign made canonical (w >= 0): the file's -q.
  EXPECT_NEAR(gt[0].second.q[0], -0.6132, 1e-3);
  EXPECT_NEAR(gt[0].second.q[3], 0.3986, 1e-3);

  // The Kinect has no gyroscope: an accelerometer sensor, not an IMU whose gyro a VIO plugin
  // would read as "not rotating".
  ASSERT_NE(sensor_named(c, "accelerometer"), nullptr);
  EXPECT_EQ(sensor_named(c, "accelerometer")->type, slamperf::dataset::SensorType::Accelerometer);
  EXPECT_EQ(c.find_sensor(slamperf::dataset::SensorType::Imu), nullptr);
  auto accel = payload_of(c, "accelerometer", 1);
  ASSERT_EQ(accel.size(), sizeof(slamperf::dataset::AccelSample));
  slamperf::dataset::AccelSample s;
  std::memcpy(&s, accel.data(), sizeof(s));
  EXPECT_EQ(s.accel[0], -0.0402);
  EXPECT_EQ(s.accel[1], -9.4284);
  EXPECT_EQ(s.accel[2], -1.7880);
}

TEST(TumConvert, MaxDiffAndCameraOptions) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  SLAMPERF_REQUIRE_SHARED_DATA("tum_trajectories");
  slamperf::test::TempDir tmp;
  const fs::path seq = tmp / "sequence";
  TumLayout layout(seq);
  std::vector<std::string> warnings;
  auto o = collecting_options(warnings);
  EXPECT_NE(error_of([&] { convert_tum(seq, tmp / "a.spseq", o); }).find("cannot tell the Freiburg camera"),
            std::string::npos);
  o.tum_camera = "fr3";
  o.tum_max_diff_s = 0.0215;  // r4-d4 (.021) now pairs too
  convert_tum(seq, tmp / "a.spseq", o);
  Container c = Container::open(tmp / "a.spseq");
  EXPECT_EQ(timestamps_of(c, "depth").back(), 1305031098921000000);
  EXPECT_EQ(timestamps_of(c, "rgb").size(), 4u);
  EXPECT_EQ(sensor_named(c, "rgb")->camera.fx, 535.4);
  EXPECT_EQ(sensor_named(c, "rgb")->camera.distortion, slamperf::dataset::Distortion::None);
}

TEST(TumBadInput, EachProblemIsOneLineNamingTheFile) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  SLAMPERF_REQUIRE_SHARED_DATA("tum_trajectories");
  slamperf::test::TempDir tmp;
  const fs::path seq = tmp / "fr1_bad";
  TumLayout layout(seq);
  std::vector<std::string> warnings;
  auto o = collecting_options(warnings);
  const fs::path out = tmp / "bad.spseq";

  // A listed image that is missing: warning with the count, the pair is skipped.
  fs::remove(layout.rgb(1));
  auto summary = convert_tum(seq, tmp / "incomplete.spseq", o);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("1 of 3 RGB/depth pairs skipped"), std::string::npos) << warnings[0];
  EXPECT_EQ(summary.frames_per_sensor.at("rgb"), 2u);
  fs::copy_file(tum_color_png(), layout.rgb(1));

  // Mismatched size.
  cv::Mat small(240, 320, CV_8UC3, cv::Scalar(1, 2, 3));
  ASSERT_TRUE(cv::imwrite(layout.rgb(3).string(), small));
  EXPECT_EQ(error_of([&] { convert_tum(seq, out, o); }),
            layout.rgb(3).string() + ": image is 320x240, expected 640x480 like the sequence's first image (listed at " +
                (seq / "rgb.txt").string() + ":7)");
  EXPECT_FALSE(fs::exists(out)) << "a failed conversion must not leave a container";

  // Unreadable image.
  write_text(layout.rgb(3), "this is not a PNG");
  EXPECT_EQ(error_of([&] { convert_tum(seq, out, o); }),
            layout.rgb(3).string() + ": unreadable or corrupt image (listed at " + (seq / "rgb.txt").string() + ":7)");
  fs::remove(layout.rgb(3));
  fs::copy_file(tum_color_png(), layout.rgb(3));

  // 8-bit depth.
  cv::Mat depth8(480, 640, CV_8UC1, cv::Scalar(9));
  ASSERT_TRUE(cv::imwrite(layout.depth(1).string(), depth8));
  EXPECT_EQ(error_of([&] { convert_tum(seq, out, o); }),
            layout.depth(1).string() + ": image is 8-bit with 1 channel(s), expected 16-bit single-channel depth (listed at " +
                (seq / "depth.txt").string() + ":5)");
  fs::remove(layout.depth(1));
  fs::copy_file(tum_depth_png(), layout.depth(1));

  // Non-monotonic timestamps.
  std::string rgb_txt = slamperf::test::read_file(seq / "rgb.txt");
  write_text(seq / "rgb.txt", rgb_txt + "1305031098.850000 rgb/x.png\n");
  EXPECT_EQ(error_of([&] { convert_tum(seq, out, o); }),
            (seq / "rgb.txt").string() + ":9: timestamp is not after the previous one (line 8)");
  write_text(seq / "rgb.txt", rgb_txt + "1305031099.0 rgb/x.png extra\nbad rgb/y.png\n");
  EXPECT_EQ(error_of([&] { convert_tum(seq, out, o); }), (seq / "rgb.txt").string() + ":10: 'bad' is not a time in seconds");
  write_text(seq / "rgb.txt", rgb_txt);

  // Ground truth with a broken row: the trajectory reader names file and line.
  std::string gt = slamperf::test::read_file(seq / "groundtruth.txt");
  write_text(seq / "groundtruth.txt", gt + "1305031200.0 1 2 3\n");
  EXPECT_NE(error_of([&] { convert_tum(seq, out, o); }).find((seq / "groundtruth.txt").string() + ":104"), std::string::npos);
  write_text(seq / "groundtruth.txt", gt);

  // Wrong directory.
  EXPECT_EQ(error_of([&] { convert_tum(seq / "rgb", out, o); }), (seq / "rgb").string() + ": no rgb.txt (TUM RGB-D layout)");
  EXPECT_EQ(error_of([&] { convert_tum(tmp / "absent", out, o); }), (tmp / "absent").string() + ": TUM sequence directory not found");
  EXPECT_EQ(error_of([&] { convert_directory(seq / "rgb", out, o); }).find((seq / "rgb").string() + ": not a known dataset layout"), 0u);

  EXPECT_EQ(warnings.size(), 1u);
  convert_tum(seq, out, o);  // repaired: converts again
  EXPECT_TRUE(fs::exists(out));
}
