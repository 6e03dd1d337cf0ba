// `convert rgbd-folder` with TUM, KITTI (real kitti_odom_poses) and Redwood .log ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "runner/common/error.h"
#include "runner/convert/rgbd_folder_converter.h"
#include "tests/convert/convert_test_helpers.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::convert;
using namespace slamperf::convert::test;
using slamperf::dataset::Container;

namespace {

// Four frames named 1, 2, 10, 11 (natural order), real TUM images.
RgbdFolderInput make_folders(const fs::path& root) {
  fs::create_directories(root / "color");
  fs::create_directories(root / "depth");
  for (int n : {1, 2, 10, 11}) {
    fs::copy_file(tum_color_png(), root / "color" / (std::to_string(n) + ".png"));
    fs::copy_file(tum_depth_png(), root / "depth" / (std::to_string(n) + ".png"));
  }
  write_text(root / "color" / "notes.txt", "not an image");
  RgbdFolderInput in;
  in.color_dir = root / "color";
  in.depth_dir = root / "depth";
  in.fx = 525, in.fy = 526, in.cx = 319.5, in.cy = 239.5;
  in.depth_scale = 1000;
  return in;
}

}  // namespace

TEST(RgbdFolderConvert, RateIntrinsicsAndKittiGroundTruth) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  SLAMPERF_REQUIRE_SHARED_DATA("kitti_odom_poses");
  slamperf::test::TempDir tmp;
  RgbdFolderInput in = make_folders(tmp.path());
  // The first 4 poses of KITTI sequence 00: one per frame, by index.
  std::ifstream kitti(slamperf::test::shared_data() / "kitti_odom_poses/dataset/kitti_odom/gt_poses/00.txt");
  std::ofstream out(tmp / "gt.txt");
  std::string line;
  std::vector<std::string> rows;
  for (int n = 0; n < 4 && std::getline(kitti, line); ++n) out << line << "\n", rows.push_back(line);
  out.close();
  in.rate_hz = 10;
  in.groundtruth_file = tmp / "gt.txt";
  in.groundtruth_format = slamperf::TrajectoryFormat::Kitti;
  std::vector<std::string> warnings;
  convert_rgbd_folder(in, tmp / "k.spseq", collecting_options(warnings));
  Container c = Container::open(tmp / "k.spseq");
  const std::vector<int64_t> stamps = {0, 100000000, 200000000, 300000000};
  EXPECT_EQ(timestamps_of(c, "rgb"), stamps);
  EXPECT_EQ(timestamps_of(c, "depth"), stamps);
  const auto* rgb = sensor_named(c, "rgb");
  const auto* depth = sensor_named(c, "depth");
  ASSERT_TRUE(rgb && depth);
  EXPECT_EQ(rgb->camera.fx, 525);
  EXPECT_EQ(rgb->camera.fy, 526);
  EXPECT_EQ(rgb->camera.cx, 319.5);
  EXPECT_EQ(depth->camera.depth_scale, 1000);
  EXPECT_DOUBLE_EQ(rgb->rate_hz, 10);
  EXPECT_EQ(payload_of(c, "rgb", 2), reference_pixels(in.color_dir / "10.png", slamperf::dataset::PixelFormat::Rgb8));
  auto gt = c.ground_truth();
  ASSERT_EQ(gt.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(gt[i].first, stamps[i]);
  // Row 1 of 00.txt: translation is columns 4, 8, 12.
  EXPECT_NEAR(gt[1].second.t[0], -4.690294e-02, 1e-9);
  EXPECT_NEAR(gt[1].second.t[1], -2.839928e-02, 1e-9);
  EXPECT_NEAR(gt[1].second.t[2], 8.586941e-01, 1e-9);
}

TEST(RgbdFolderConvert, TimestampsFileWithTumAndRedwoodGroundTruth) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  slamperf::test::TempDir tmp;
  RgbdFolderInput in = make_folders(tmp.path());
  write_text(tmp / "times.txt", "# seconds\n100.0\n100.05\n100.1\n100.125\n");
  in.timestamps_file = tmp / "times.txt";
  write_text(tmp / "gt.tum", "100.0 1 2 3 0 0 0 1\n100.1 1.5 2 3 0 0 0 1\n");
  in.groundtruth_file = tmp / "gt.tum";  // format guessed
  std::vector<std::string> warnings;
  convert_rgbd_folder(in, tmp / "t.spseq", collecting_options(warnings));
  Container c = Container::open(tmp / "t.spseq");
  EXPECT_EQ(timestamps_of(c, "rgb"), (std::vector<int64_t>{100000000000, 100050000000, 100100000000, 100125000000}));
  auto gt = c.ground_truth();
  ASSERT_EQ(gt.size(), 2u);
  EXPECT_EQ(gt[1].first, 100100000000);
  EXPECT_EQ(gt[1].second.t[0], 1.5);

  // Redwood / Open3D .log: metadata "index index+1 total", then the 4x4 camera-to-world.
  write_text(tmp / "traj.log",
             "0 1 4\n1 0 0 0.5\n0 1 0 0\n0 0 1 0\n0 0 0 1\n"
             "3 4 4\n0 -1 0 1\n1 0 0 2\n0 0 1 3\n0 0 0 1\n");
  in.groundtruth_file = tmp / "traj.log";
  in.groundtruth_format = slamperf::TrajectoryFormat::RedwoodLog;
  convert_rgbd_folder(in, tmp / "r.spseq", collecting_options(warnings));
  gt = Container::open(tmp / "r.spseq").ground_truth();
  ASSERT_EQ(gt.size(), 2u);
  EXPECT_EQ(gt[0].first, 100000000000);
  EXPECT_EQ(gt[1].first, 100125000000);  // frame 3's timestamp
  EXPECT_EQ(gt[0].second.t[0], 0.5);
  EXPECT_EQ(gt[1].second.t[1], 2);
  EXPECT_NEAR(gt[1].second.q[2], std::sqrt(0.5), 1e-12);  // 90 degrees about z
  EXPECT_TRUE(warnings.empty());
}

TEST(RgbdFolderBadInput, CountsSizesIndicesAndOptions) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  slamperf::test::TempDir tmp;
  RgbdFolderInput in = make_folders(tmp.path());
  std::vector<std::string> warnings;
  auto o = collecting_options(warnings);
  const fs::path out = tmp / "x.spseq";

  write_text(tmp / "traj.log", "7 8 9\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  in.groundtruth_file = tmp / "traj.log";
  EXPECT_EQ(error_of([&] { convert_rgbd_folder(in, out, o); }),
            (tmp / "traj.log").string() + ": pose for frame 7 but the folders have 4 frames");
  in.groundtruth_file.clear();

  write_text(tmp / "times.txt", "1\n2\n3\n");
  in.timestamps_file = tmp / "times.txt";
  EXPECT_EQ(error_of([&] { convert_rgbd_folder(in, out, o); }),
            (tmp / "times.txt").string() + ": has 3 timestamps for 4 frames");
  write_text(tmp / "times.txt", "1\n2\n2\n3\n");
  EXPECT_EQ(error_of([&] { convert_rgbd_folder(in, out, o); }),
            (tmp / "times.txt").string() + ":3: timestamp is not after the previous one (line 2)");
  in.timestamps_file.clear();

  cv::Mat other(100, 100, CV_16UC1, cv::Scalar(1000));
  ASSERT_TRUE(cv::imwrite((in.depth_dir / "11.png").string(), other));
  EXPECT_EQ(error_of([&] { convert_rgbd_folder(in, out, o); }),
            (in.depth_dir / "11.png").string() + ": image is 100x100, expected 640x480 like the sequence's first image");
  fs::remove(in.depth_dir / "11.png");
  EXPECT_EQ(error_of([&] { convert_rgbd_folder(in, out, o); }),
            in.color_dir.string() + " has 4 images but " + in.depth_dir.string() + " has 3; they are paired by order");
  in.depth_dir = tmp / "nope";
  EXPECT_EQ(error_of([&] { convert_rgbd_folder(in, out, o); }), (tmp / "nope").string() + ": depth directory not found");
  in.depth_scale = 0;
  EXPECT_THROW(convert_rgbd_folder(in, out, o), slamperf::UsageError);
  EXPECT_FALSE(fs::exists(out));
}
