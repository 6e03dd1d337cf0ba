// Reconstruction error building blocks: k-d tree distances against brute force, the summary
// statistics, known offsets, the alignment applied to the estimate, subsampling, and the PLY
// writer read back by the PLY reader.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "runner/cloud/ply_reader.h"
#include "runner/cloud/ply_writer.h"
#include "runner/common/error.h"
#include "runner/metrics/cloud_distances.h"
#include "runner/metrics/reconstruction_error.h"
#include "tests/support/test_support.h"

namespace m = slamperf::metrics;

namespace {

std::vector<float> random_cloud(std::mt19937& rng, size_t n, float extent) {
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<float> xyz(3 * n);
  for (float& v : xyz) v = u(rng);
  return xyz;
}

// A z = 0 grid of `side` x `side` points at `spacing` metres.
std::vector<float> grid_plane(int side, float spacing) {
  std::vector<float> xyz;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) xyz.insert(xyz.end(), {static_cast<float>(i) * spacing, static_cast<float>(j) * spacing, 0.0f});
  return xyz;
}

std::vector<float> transformed(const std::vector<float>& xyz, const Eigen::Matrix4d& t) {
  std::vector<float> out;
  for (size_t i = 0; i < xyz.size(); i += 3) {
    const Eigen::Vector4d p = t * Eigen::Vector4d(xyz[i], xyz[i + 1], xyz[i + 2], 1);
    out.insert(out.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
  }
  return out;
}

TEST(CloudDistances, NearestNeighboursMatchBruteForce) {
  std::mt19937 rng(7);
  const std::vector<float> ref = random_cloud(rng, 2000, 1.0f);
  std::vector<float> queries = random_cloud(rng, 1500, 1.3f);  // some outside the cloud's box
  queries.insert(queries.end(), ref.begin(), ref.begin() + 30);  // exact hits: distance 0
  const m::NearestNeighbourIndex index(ref);
  ASSERT_EQ(index.size(), 2000u);
  const std::vector<double> d = m::nearest_distances(queries, index, 1);
  ASSERT_EQ(d.size(), queries.size() / 3);
  for (size_t q = 0; q < d.size(); ++q) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t r = 0; r < ref.size(); r += 3) {
      const double dx = double(queries[3 * q]) - ref[r], dy = double(queries[3 * q + 1]) - ref[r + 1],
                   dz = double(queries[3 * q + 2]) - ref[r + 2];
      best = std::min(best, dx * dx + dy * dy + dz * dz);
    }
    ASSERT_NEAR(d[q], std::sqrt(best), 1e-6) << "query " << q;
  }
  for (size_t q = 1500; q < d.size(); ++q) EXPECT_EQ(d[q], 0.0);
}

TEST(CloudDistances, ThreadsDoNotChangeTheDistances) {
  std::mt19937 rng(11);
  const std::vector<float> ref = random_cloud(rng, 5000, 1.0f);
  const std::vector<float> queries = random_cloud(rng, 70000, 1.0f);  // enough for 3 threads
  const m::NearestNeighbourIndex index(ref);
  EXPECT_EQ(m::nearest_distances(queries, index, 1), m::nearest_distances(queries, index, 3));
}

TEST(CloudDistances, SummaryStatistics) {
  const std::vector<double> d = {0.03, 0.005, 0.1, 0.015};
  const m::CloudDistanceStats s = m::summarize_distances(d);
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 0.0375);
  EXPECT_DOUBLE_EQ(s.median, 0.0225);  // numpy: mean of the two middle values
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt((0.03 * 0.03 + 0.005 * 0.005 + 0.1 * 0.1 + 0.015 * 0.015) / 4));
  EXPECT_DOUBLE_EQ(s.within_1cm, 0.25);
  EXPECT_DOUBLE_EQ(s.within_2cm, 0.5);
  EXPECT_DOUBLE_EQ(s.within_5cm, 0.75);
  const auto j = m::to_json(s);
  for (const char* key : {"mean", "median", "rmse", "within_1cm", "within_2cm", "within_5cm", "n"})
    EXPECT_TRUE(j.contains(key)) << key;
}

// The grid's points are 5 cm apart: the nearest point of a plane lifted by 1 cm is right below.
TEST(ReconstructionError, CloudShiftedByOneCentimetre) {
  const std::vector<float> model = grid_plane(60, 0.05f);
  Eigen::Matrix4d lift = Eigen::Matrix4d::Identity();
  lift(2, 3) = 0.01;
  const std::vector<float> estimate = transformed(model, lift);
  const m::ReconstructionResult r = m::reconstruction_error(model, estimate, Eigen::Matrix4d::Identity());
  EXPECT_EQ(r.est_points, 3600u);
  EXPECT_EQ(r.ref_points, 3600u);
  for (const m::CloudDistanceStats* s : {&r.accuracy, &r.completeness}) {
    EXPECT_NEAR(s->mean, 0.01, 1e-6);
    EXPECT_NEAR(s->median, 0.01, 1e-6);
    EXPECT_NEAR(s->rmse, 0.01, 1e-6);
    EXPECT_EQ(s->within_2cm, 1.0);
    EXPECT_EQ(s->within_5cm, 1.0);
  }
}

// A model seen from an estimate whose world frame differs by a known SE(3) / Sim(3): the
// alignment [c R | t] maps the estimate back onto the model exactly.
TEST(ReconstructionError, AlignmentMapsTheEstimateOntoTheModel) {
  std::mt19937 rng(3);
  const std::vector<float> model = random_cloud(rng, 4000, 2.0f);
  for (double scale : {1.0, 0.5}) {
    Eigen::Matrix4d est_to_ref = Eigen::Matrix4d::Identity();
    est_to_ref.topLeftCorner<3, 3>() =
        scale * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    est_to_ref.topRightCorner<3, 1>() = Eigen::Vector3d(0.4, -1.2, 2.5);
    const std::vector<float> estimate = transformed(model, est_to_ref.inverse());
    const m::ReconstructionResult aligned = m::reconstruction_error(model, estimate, est_to_ref);
    EXPECT_LT(aligned.accuracy.mean, 1e-5) << "scale " << scale;
    EXPECT_LT(aligned.completeness.mean, 1e-5) << "scale " << scale;
    EXPECT_EQ(aligned.accuracy.within_1cm, 1.0) << "scale " << scale;
    // Left unaligned (or aligned the wrong way round) the clouds are metres apart.
    EXPECT_GT(m::reconstruction_error(model, estimate, Eigen::Matrix4d::Identity()).accuracy.mean, 0.1);
    EXPECT_GT(m::reconstruction_error(model, estimate, est_to_ref.inverse()).accuracy.mean, 0.1);
  }
}

TEST(ReconstructionError, NonFinitePointsAreIgnoredAndAnEmptyCloudIsAnError) {
  const std::vector<float> model = grid_plane(10, 0.05f);
  std::vector<float> estimate = model;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  estimate.insert(estimate.end(), {nan, 0, 0, 0, std::numeric_limits<float>::infinity(), 0});
  const m::ReconstructionResult r = m::reconstruction_error(model, estimate, Eigen::Matrix4d::Identity());
  EXPECT_EQ(r.est_points, 100u);
  EXPECT_EQ(r.accuracy.mean, 0.0);
  EXPECT_THROW(m::reconstruction_error(model, std::vector<float>{nan, nan, nan}, Eigen::Matrix4d::Identity()),
               slamperf::UserError);
  EXPECT_THROW(m::reconstruction_error({}, model, Eigen::Matrix4d::Identity()), slamperf::UserError);
}

TEST(ReconstructionError, LargeCloudsAreQueriedAtEvenlySpacedPoints) {
  const std::vector<float> model = grid_plane(40, 0.05f);  // 1600 points
  Eigen::Matrix4d lift = Eigen::Matrix4d::Identity();
  lift(2, 3) = 0.02;
  m::ReconstructionOptions options;
  options.max_query_points = 100;
  const m::ReconstructionResult r = m::reconstruction_error(model, transformed(model, lift), Eigen::Matrix4d::Identity(), options);
  EXPECT_EQ(r.accuracy.n, 100u);
  EXPECT_EQ(r.completeness.n, 100u);
  EXPECT_EQ(r.est_points, 1600u);  // every point is still searched as a neighbour
  EXPECT_NEAR(r.accuracy.mean, 0.02, 1e-6);
  const auto again = m::reconstruction_error(model, transformed(model, lift), Eigen::Matrix4d::Identity(), options);
  EXPECT_EQ(again.accuracy.mean, r.accuracy.mean);
  nlohmann::json block;
  m::add_to_json(r, block);
  EXPECT_EQ(block["rer"]["n"], 100);
  EXPECT_EQ(block["rer"]["points"], 1600);
  EXPECT_EQ(block["completeness"]["points"], 1600);
}

TEST(PlyWriter, WritesWhatTheReaderReadsBack) {
  slamperf::test::TempDir dir;
  const std::vector<float> xyz = {1.5f, -2.25f, 3.0f, 0.0f, 1e-7f, -1e6f};
  slamperf::cloud::write_ply_vertices(dir / "c.ply", xyz);
  EXPECT_EQ(slamperf::cloud::read_ply_vertices(dir / "c.ply"), xyz);
  EXPECT_FALSE(std::filesystem::exists(dir / "c.ply.partial"));
  slamperf::cloud::write_ply_vertices(dir / "empty.ply", {});
  EXPECT_TRUE(slamperf::cloud::read_ply_vertices(dir / "empty.ply").empty());
  try {
    slamperf::cloud::write_ply_vertices(dir / "missing-dir" / "c.ply", xyz);
    ADD_FAILURE() << "no error";
  } catch (const slamperf::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("missing-dir/c.ply: cannot create"), std::string::npos) << e.what();
  }
}

}  // namespace
