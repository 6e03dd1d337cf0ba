// Writers round-trip through the readers.
#include <gtest/gtest.h>

#include "runner/common/error.h"
#include "runner/trajectory/trajectory_io.h"
#include "tests/support/test_support.h"

namespace slamperf {
namespace {

Trajectory sample() {
  Trajectory t;
  for (int i = 0; i < 5; ++i) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    p.translation() = Eigen::Vector3d(0.1 * i, -2.5, 1e-3 * i);
    t.push_back(1305031102160407123 + i * 33'333'333, p);
  }
  return t;
}

TEST(TumWriter, RoundTripKeepsNanosecondsExactly) {
  test::TempDir dir;
  const Trajectory t = sample();
  write_tum(dir / "t.tum", t);
  const Trajectory back = read_tum(dir / "t.tum");
  EXPECT_EQ(back.stamps_ns, t.stamps_ns);
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_LT((back.poses[i].translation() - t.poses[i].translation()).norm(), 1e-9);
    EXPECT_TRUE(back.poses[i].linear().isApprox(t.poses[i].linear(), 1e-8));
  }
}

TEST(TumWriter, NegativeStampsAndUnwritablePath) {
  test::TempDir dir;
  Trajectory t;
  t.push_back(-1'500'000'000, Eigen::Isometry3d::Identity());
  write_tum(dir / "n.tum", t);
  EXPECT_EQ(read_tum(dir / "n.tum").stamps_ns[0], -1'500'000'000);
  EXPECT_THROW(write_tum(dir / "no/such/dir.tum", t), UserError);
}

TEST(KittiWriter, RoundTripIsExact) {
  test::TempDir dir;
  const Trajectory t = sample();
  write_kitti(dir / "t.txt", t);
  const Trajectory back = read_kitti(dir / "t.txt");
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(back.poses[i].matrix(), t.poses[i].matrix());
}

}  // namespace
}  // namespace slamperf
