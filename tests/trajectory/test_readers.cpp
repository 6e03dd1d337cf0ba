// Trajectory readers on the real sample files and on malformed input.
#include <gtest/gtest.h>

#include <fstream>

#include "runner/common/error.h"
#include "runner/trajectory/trajectory_io.h"
#include "tests/support/test_support.h"

namespace slamperf {
namespace {

using test::shared_data;
using test::TempDir;

std::filesystem::path write(const TempDir& dir, const std::string& name, const std::string& text) {
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::filesystem::path& p, TrajectoryFormat f) {
  try {
    read_trajectory(p, f);
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TumReader, RealGroundTruth) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_trajectories");
  const auto path = shared_data() / "tum_trajectories/freiburg1_xyz-groundtruth.txt";
  EXPECT_EQ(guess_trajectory_format(path), TrajectoryFormat::Tum);
  const Trajectory t = read_trajectory(path);
  ASSERT_EQ(t.size(), 3000u);
  EXPECT_EQ(t.stamp_kind, StampKind::Nanoseconds);
  EXPECT_EQ(t.stamps_ns[0], 1305031098665900000);  // "1305031098.6659" exactly
  EXPECT_TRUE(t.poses[0].translation().isApprox(Eigen::Vector3d(1.3563, 0.6305, 1.6380)));
  // 0.6132 0.5962 -0.3311 -0.3986 (x y z w), normalised.
  const Eigen::Quaterniond q(t.poses[0].rotation());
  const Eigen::Vector4d raw(0.6132, 0.5962, -0.3311, -0.3986);
  EXPECT_NEAR(std::fabs(q.coeffs().dot(raw.normalized())), 1.0, 1e-12);
}

TEST(TumReader, StampsAreExactNanoseconds) {
  TempDir dir;
  const auto p = write(dir, "s.txt",
                       "1305031102.160407 0 0 0 0 0 0 1\n"
                       "1403715273.262142976 0 0 0 0 0 0 1\n"
                       "5 0 0 0 0 0 0 1\n"
                       "0.0000000014 0 0 0 0 0 0 1\n"
                       "1.5e3 0 0 0 0 0 0 1\n");
  const Trajectory t = read_tum(p);
  EXPECT_EQ(t.stamps_ns, (std::vector<int64_t>{1305031102160407000, 1403715273262142976, 5'000'000'000, 1,
                                               1'500'000'000'000}));
  const auto s = stamps_seconds(t);
  EXPECT_EQ(s[0], 1305031102.160407);  // the double evo's parser would produce
}

TEST(TumReader, MalformedLinesNameFileLineAndReason) {
  TempDir dir;
  const std::string d = dir.path().string() + "/";
  EXPECT_EQ(error_of(write(dir, "a.txt", "0 0 0 0 0 0 0 1 9\n"), TrajectoryFormat::Tum),
            d + "a.txt:1: expected 8 fields 'timestamp tx ty tz qx qy qz qw', found 9");
  EXPECT_EQ(error_of(write(dir, "b.txt", "# c\n\n0 0 0 0 0 0 0 1\n0 x 0 0 0 0 0 1\n"), TrajectoryFormat::Tum),
            d + "b.txt:4: tx 'x' is not a number");
  EXPECT_EQ(error_of(write(dir, "c.txt", "0 0 0 0 0 0 0 inf\n"), TrajectoryFormat::Tum),
            d + "c.txt:1: qw is inf (not finite)");
  EXPECT_EQ(error_of(write(dir, "d.txt", "1.2.3 0 0 0 0 0 0 1\n"), TrajectoryFormat::Tum),
            d + "d.txt:1: timestamp '1.2.3' is not a number");
  EXPECT_EQ(error_of(write(dir, "e.txt", "0 0 0 0 0 0 0 0\n"), TrajectoryFormat::Tum),
            d + "e.txt:1: quaternion has zero norm");
  EXPECT_EQ(error_of(dir / "none.txt", TrajectoryFormat::Tum), d + "none.txt: cannot open: no such file");
}

TEST(TumReader, QuaternionIsNormalised) {
  TempDir dir;
  const Trajectory t = read_tum(write(dir, "q.txt", "0 1 2 3 0 0 0 2\n"));
  EXPECT_TRUE(t.poses[0].linear().isApprox(Eigen::Matrix3d::Identity(), 1e-15));
}

TEST(KittiReader, PlainAndIndexedRealFiles) {
  SLAMPERF_REQUIRE_SHARED_DATA("kitti_odom_poses");
  const auto base = shared_data() / "kitti_odom_poses";
  const Trajectory gt = read_trajectory(base / "dataset/kitti_odom/gt_poses/00.txt");
  ASSERT_EQ(gt.size(), 4541u);
  EXPECT_EQ(gt.stamp_kind, StampKind::FrameIndex);
  EXPECT_EQ(gt.stamps_ns[4540], 4540);
  const Trajectory indexed = read_trajectory(base / "result/example_0/09.txt");
  ASSERT_EQ(indexed.size(), 1589u);
  EXPECT_EQ(indexed.stamps_ns.front(), 2);
  EXPECT_EQ(indexed.stamps_ns.back(), 1590);
  EXPECT_NEAR(indexed.poses[1].translation().z(), 0.015278999087073218, 1e-17);
}

TEST(KittiReader, Malformed) {
  TempDir dir;
  const std::string d = dir.path().string() + "/";
  EXPECT_EQ(error_of(write(dir, "a.txt", "1 0 0 0 0 1 0 0 0 0 1\n"), TrajectoryFormat::Kitti),
            d + "a.txt:1: expected 12 values (3x4 pose) or 13 (frame index + 3x4 pose), found 11");
  EXPECT_EQ(error_of(write(dir, "b.txt", "1 0 0 0 0 1 0 0 0 0 2 0\n"), TrajectoryFormat::Kitti),
            d + "b.txt:1: rotation block is not orthonormal (|R^T R - I| = 3)");
  EXPECT_EQ(error_of(write(dir, "c.txt", "3 1 0 0 0 0 1 0 0 0 0 1 0\n2 1 0 0 0 0 1 0 0 0 0 1 0\n"),
                     TrajectoryFormat::Kitti),
            d + "c.txt:2: frame index 2 does not increase");
  EXPECT_EQ(error_of(write(dir, "e.txt", "1.5 1 0 0 0 0 1 0 0 0 0 1 0\n"), TrajectoryFormat::Kitti),
            d + "e.txt:1: frame index '1.5' is not a non-negative integer");
}

TEST(EurocReader, RealGroundTruthCsv) {
  SLAMPERF_REQUIRE_SHARED_DATA("euroc_micro_v101");
  const auto path = shared_data() / "euroc_micro_v101/mav0/state_groundtruth_estimate0/data.csv";
  EXPECT_EQ(guess_trajectory_format(path), TrajectoryFormat::Euroc);
  const Trajectory t = read_trajectory(path);
  ASSERT_GT(t.size(), 10u);
  EXPECT_EQ(t.stamps_ns[0], 1403715273262142976);
  EXPECT_TRUE(t.poses[0].translation().isApprox(Eigen::Vector3d(0.878895, 2.1834, 0.948427)));
  // Same poses as the TUM export of the same ground truth (w x y z order handled).
  const Trajectory tum = read_trajectory(shared_data() / "euroc_micro_v101/extras_groundtruth/V1_01_easy.txt");
  EXPECT_TRUE(t.poses[0].linear().isApprox(tum.poses[0].linear(), 1e-5));
}

TEST(EurocReader, Malformed) {
  TempDir dir;
  const std::string d = dir.path().string() + "/";
  EXPECT_EQ(error_of(write(dir, "a.csv", "#t,x\n12,1,2,3,1,0,0\n"), TrajectoryFormat::Euroc),
            d + "a.csv:2: expected at least 8 columns 't[ns],px,py,pz,qw,qx,qy,qz', found 7");
  EXPECT_EQ(error_of(write(dir, "b.csv", "1.5,1,2,3,1,0,0,0\n"), TrajectoryFormat::Euroc),
            d + "b.csv:1: timestamp [ns] '1.5' is not an integer");
}

TEST(RedwoodLogReader, PosesAndErrors) {
  TempDir dir;
  const auto p = write(dir, "t.log",
                       "0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 0 0 1\n"
                       "1 1 2\n0 -1 0 0\n1 0 0 0\n0 0 1 0\n0 0 0 1\n");
  EXPECT_EQ(guess_trajectory_format(p), TrajectoryFormat::RedwoodLog);
  const Trajectory t = read_trajectory(p);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.stamp_kind, StampKind::FrameIndex);
  EXPECT_EQ(t.stamps_ns, (std::vector<int64_t>{0, 1}));
  EXPECT_TRUE(t.poses[0].translation().isApprox(Eigen::Vector3d(2, 3, 4)));
  EXPECT_EQ(t.poses[1].linear()(0, 1), -1.0);
  const std::string d = dir.path().string() + "/";
  EXPECT_EQ(error_of(write(dir, "a.log", "0 0 1\n1 0 0 0\n0 1 0 0\n"), TrajectoryFormat::RedwoodLog),
            d + "a.log:3: file ends where a matrix row was expected");
  EXPECT_EQ(error_of(write(dir, "b.log", "0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 1 1\n"), TrajectoryFormat::RedwoodLog),
            d + "b.log:5: last matrix row is not 0 0 0 1");
  EXPECT_EQ(error_of(write(dir, "c.log", "0 0\n"), TrajectoryFormat::RedwoodLog),
            d + "c.log:1: expected a metadata line of 3 integers, found 2 fields");
}

// The format is guessed from the first 64 KiB; a longer run of comments before the first data
// line is read on, and a file without line ends in that span is read whole.
TEST(FormatNames, GuessLooksPastALongHeader) {
  TempDir dir;
  std::string comments;
  while (comments.size() < 70 * 1024) comments += "# a header line of a long comment block\n";
  EXPECT_EQ(guess_trajectory_format(write(dir, "h.txt", comments + "1 0 0 0 0 1 0 0 0 0 1 0\n")), TrajectoryFormat::Kitti);
  EXPECT_EQ(guess_trajectory_format(write(dir, "w.txt", "#" + std::string(70 * 1024, 'x') + "\n1 2 3 4 5 6 7 8\n")),
            TrajectoryFormat::Tum);
  EXPECT_THROW(guess_trajectory_format(write(dir, "c.txt", comments)), UserError);
  EXPECT_THROW(guess_trajectory_format(dir / "missing.txt"), UserError);
}

TEST(FormatNames, ParseAndGuess) {
  EXPECT_EQ(parse_trajectory_format("kitti"), TrajectoryFormat::Kitti);
  EXPECT_EQ(parse_trajectory_format("redwood"), TrajectoryFormat::RedwoodLog);
  EXPECT_THROW(parse_trajectory_format("bag"), UsageError);
  TempDir dir;
  EXPECT_EQ(guess_trajectory_format(write(dir, "k.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n")), TrajectoryFormat::Kitti);
  EXPECT_THROW(guess_trajectory_format(write(dir, "x.txt", "1 2 3\n")), UserError);
}

}  // namespace
}  // namespace slamperf

namespace slamperf {
namespace {

TEST(HostileTrajectories, OverflowingValuesAreOutOfRangeNotSilentlyWrong) {
  TempDir d;
  // The quaternion's norm overflows: dividing by inf would give the identity without a word.
  EXPECT_EQ(error_of(write(d, "q.txt", "1.0 0 0 0 1e200 1e200 0 1e200\n"), TrajectoryFormat::Tum),
            (d / "q.txt").string() + ":1: quaternion is out of range (its norm is not finite)");
  // Ten integer digits pass the exact path but overflow int64 nanoseconds.
  EXPECT_EQ(error_of(write(d, "t.txt", "9999999999.5 0 0 0 0 0 0 1\n"), TrajectoryFormat::Tum),
            (d / "t.txt").string() + ":1: timestamp '9999999999.5' is out of range");
  const std::string pose = " 1 0 0 0 0 1 0 0 0 0 1 0\n";
  EXPECT_EQ(error_of(write(d, "k.txt", "1e30" + pose), TrajectoryFormat::Kitti),
            (d / "k.txt").string() + ":1: frame index '1e30' is out of range");
  EXPECT_EQ(error_of(write(d, "e.csv", "12345678901234567890123,0,0,0,1,0,0,0\n"), TrajectoryFormat::Euroc),
            (d / "e.csv").string() + ":1: timestamp [ns] '12345678901234567890123' is out of range");
}

TEST(HostileTrajectories, DirectoryIsNamedAsOne) {
  TempDir d;
  EXPECT_EQ(error_of(d.path(), TrajectoryFormat::Tum), d.path().string() + ": is a directory, not a trajectory file");
  try {
    guess_trajectory_format(d.path());
    ADD_FAILURE() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), d.path().string() + ": is a directory, not a trajectory file");
  }
}

TEST(HostileTrajectories, StampOrderWarningNamesFileAndLine) {
  TempDir d;
  const auto p = write(d, "t.txt", "# x\n1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 0 1\n\n1.5 0 0 0 0 0 0 1\n1.5 0 0 0 0 0 0 1\n");
  const Trajectory t = read_trajectory(p, TrajectoryFormat::Tum);
  EXPECT_EQ(stamp_order_warning(t, p), p.string() +
                                           ":5: timestamp 1500000000 ns is not after the previous one (line 3); "
                                           "2 poses out of order in all; the metrics assume time order");
  const auto ok = write(d, "ok.txt", "1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 0 1\n");
  EXPECT_EQ(stamp_order_warning(read_trajectory(ok, TrajectoryFormat::Tum), ok), "");
}

}  // namespace
}  // namespace slamperf
