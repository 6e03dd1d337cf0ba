// `convert iclnuim` on an ICL-NUIM (TUM-compatible) layout built from the real TUM frame:
// frame-index timestamps, positive-fy intrinsics with the mirrored ground truth and model,
// and the geometric check that a pixel lands on the same (mirrored) world point.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>

#include "runner/convert/convert_directory.h"
#include "runner/convert/iclnuim_converter.h"
#include "tests/convert/convert_test_helpers.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::convert;
using namespace slamperf::convert::test;
using slamperf::dataset::Container;

namespace {

// Three poses (frame indices 0..2 as timestamps), TUM order t tx ty tz qx qy qz qw.
const char* kGt =
    "0 0.1 -0.2 -2.25 0 0 0 1\n"
    "1 0.11 -0.19 -2.24 0.0087265 -0.0130896 0.0043633 0.9998672\n"
    "2 0.12 -0.18 -2.23 0.0174524 -0.0261769 0.0087265 0.9994688\n";

void make_layout(const fs::path& dir) {
  fs::create_directories(dir / "rgb");
  fs::create_directories(dir / "depth");
  std::string assoc;
  for (int i = 0; i < 3; ++i) {
    fs::copy_file(tum_color_png(), dir / "rgb" / (std::to_string(i) + ".png"));
    fs::copy_file(tum_depth_png(), dir / "depth" / (std::to_string(i) + ".png"));
    assoc += std::to_string(i) + " depth/" + std::to_string(i) + ".png " + std::to_string(i) + " rgb/" +
             std::to_string(i) + ".png\n";
  }
  write_text(dir / "associations.txt", assoc);
  write_text(dir / "livingRoom2.gt.freiburg", kGt);
}

Eigen::Isometry3d to_isometry(const slamperf::dataset::PoseSample& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.q[3], p.q[0], p.q[1], p.q[2]).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.t[0], p.t[1], p.t[2]);
  return T;
}

}  // namespace

TEST(IclNuimConvert, TimestampsIntrinsicsAndMirroredGroundTruth) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  slamperf::test::TempDir tmp;
  const fs::path seq = tmp / "living_room_traj2_frei_png";
  make_layout(seq);
  EXPECT_EQ(detect_layout(seq), Layout::IclNuim);
  // An ascii model: each vertex is stored mirrored like the poses.
  write_text(tmp / "model.ply",
             "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
             "end_header\n1 2 3\n-1 -0.5 4\n");
  std::vector<std::string> warnings;
  auto o = collecting_options(warnings);
  o.iclnuim_ply = tmp / "model.ply";
  convert_iclnuim(seq, tmp / "icl.spseq", o);
  EXPECT_TRUE(warnings.empty());
  Container c = Container::open(tmp / "icl.spseq");

  // Frame index i -> i/30 s, for images and ground truth alike.
  const std::vector<int64_t> expected = {0, 33333333, 66666667};
  EXPECT_EQ(timestamps_of(c, "rgb"), expected);
  EXPECT_EQ(timestamps_of(c, "depth"), expected);
  auto gt = c.ground_truth();
  ASSERT_EQ(gt.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(gt[i].first, expected[i]);

  const auto* rgb = sensor_named(c, "rgb");
  const auto* depth = sensor_named(c, "depth");
  ASSERT_TRUE(rgb && depth);
  EXPECT_EQ(rgb->camera.fx, 481.2);
  EXPECT_EQ(rgb->camera.fy, 480.0);  // positive: the mirror is applied to the world instead
  EXPECT_EQ(rgb->camera.cx, 319.5);
  EXPECT_EQ(rgb->camera.cy, 239.5);
  EXPECT_EQ(depth->camera.depth_scale, 5000.0);
  EXPECT_EQ(payload_of(c, "depth", 1), reference_pixels(seq / "depth/1.png", slamperf::dataset::PixelFormat::DepthU16));

  // t' = (tx, -ty, tz), q' = (-qx, qy, -qz, qw).
  EXPECT_NEAR(gt[1].second.t[0], 0.11, 1e-12);
  EXPECT_NEAR(gt[1].second.t[1], 0.19, 1e-12);
  EXPECT_NEAR(gt[1].second.t[2], -2.24, 1e-12);
  Eigen::Quaterniond q(gt[1].second.q[3], gt[1].second.q[0], gt[1].second.q[1], gt[1].second.q[2]);
  Eigen::Quaterniond expected_q(0.9998672, -0.0087265, -0.0130896, -0.0043633);
  EXPECT_NEAR(std::abs(q.dot(expected_q.normalized())), 1.0, 1e-12);

  // The geometric meaning: pixel (u, v) with depth z back-projected with the original
  // ICL-NUIM model (fy = -480, original pose) lands on world point p; with the stored model
  // (fy = +480, stored pose) it lands on F p, F = diag(1, -1, 1): the mirrored world, in which
  // the stored model lives too.
  const Eigen::Isometry3d original = [] {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(0.9994688, 0.0174524, -0.0261769, 0.0087265).normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.12, -0.18, -2.23);
    return T;
  }();
  const Eigen::Isometry3d stored = to_isometry(gt[2].second);
  for (auto [u, v, z] : {std::tuple{100.0, 50.0, 1.5}, std::tuple{600.0, 400.0, 3.0}}) {
    Eigen::Vector3d p = original * Eigen::Vector3d((u - kIclCx) / kIclFx * z, (v - kIclCy) / kIclFy * z, z);
    Eigen::Vector3d p_stored =
        stored * Eigen::Vector3d((u - rgb->camera.cx) / rgb->camera.fx * z, (v - rgb->camera.cy) / rgb->camera.fy * z, z);
    EXPECT_NEAR((p_stored - Eigen::Vector3d(p.x(), -p.y(), p.z())).norm(), 0.0, 1e-9);
  }

  auto cloud_bytes = payload_of(c, "gt-model", 0);
  ASSERT_EQ(cloud_bytes.size(), 6 * sizeof(float));
  float cloud[6];
  std::memcpy(cloud, cloud_bytes.data(), sizeof(cloud));
  EXPECT_EQ(std::vector<float>(cloud, cloud + 6), (std::vector<float>{1, -2, 3, -1, 0.5f, 4}));
}

TEST(IclNuimBadInput, WrongColumnsMissingImagesAndNoGroundTruth) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  slamperf::test::TempDir tmp;
  const fs::path seq = tmp / "icl";
  make_layout(seq);
  std::vector<std::string> warnings;
  auto o = collecting_options(warnings);
  write_text(seq / "associations.txt", "0 depth/0.png 0 rgb/0.png\n1 depth/1.png 1 rgb/1.png\n2 depth/2.png 2 rgb/9.png\n");
  convert_iclnuim(seq, tmp / "a.spseq", o);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("1 of 3 listed RGB/depth pairs skipped"), std::string::npos) << warnings[0];

  write_text(seq / "associations.txt", "0 depth/0.png 0 rgb/0.png\n1 depth/1.png 1 images/1.png\n");
  EXPECT_EQ(error_of([&] { convert_iclnuim(seq, tmp / "b.spseq", o); }),
            (seq / "associations.txt").string() + ":2: expected one rgb/ and one depth/ image, got 'depth/1.png' and 'images/1.png'");
  write_text(seq / "associations.txt", "1 depth/1.png 1 rgb/1.png\n0 depth/0.png 0 rgb/0.png\n");
  EXPECT_EQ(error_of([&] { convert_iclnuim(seq, tmp / "b.spseq", o); }),
            (seq / "associations.txt").string() + ":2: timestamp is not after the previous one (line 1)");

  fs::remove(seq / "livingRoom2.gt.freiburg");
  EXPECT_EQ(detect_layout(seq), Layout::Unknown);
  write_text(seq / "associations.txt", "0 depth/0.png 0 rgb/0.png\n");
  warnings.clear();
  convert_iclnuim(seq, tmp / "c.spseq", o);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("no *.gt.freiburg file"), std::string::npos);
  EXPECT_TRUE(Container::open(tmp / "c.spseq").ground_truth().empty());
  EXPECT_EQ(error_of([&] { convert_iclnuim(tmp / "nothing", tmp / "d.spseq", o); }),
            (tmp / "nothing").string() + ": ICL-NUIM sequence directory not found");
}
