// The summary's reconstruction blocks (run_reconstruction.h): scored against the container's
// ground-truth cloud with the ATE's alignment, the reason when they cannot be, nothing when
// there is no cloud to score.
#include <gtest/gtest.h>

#include <fstream>
#include <vector>

#include "runner/cloud/ply_writer.h"
#include "runner/dataset/container.h"
#include "runner/dataset/testing/sample_sequence.h"
#include "runner/run/final_cloud.h"
#include "runner/run/run_reconstruction.h"
#include "tests/support/test_support.h"

namespace ds = slamperf::dataset;
namespace dt = slamperf::dataset::testing;
using slamperf::run::add_reconstruction;

namespace {

nlohmann::json block_with_alignment(const std::vector<double>& matrix) {
  return {{"alias", "a"}, {"ate", {{"rmse", 0.0}, {"alignment", {{"type", "se3"}, {"matrix", matrix}}}}}};
}

// The sample cloud (40 points 0.1 x 0.2 m apart at z = 2) lifted by `dz` in the estimate's frame.
std::vector<float> sample_cloud_lifted(const ds::Container& c, float dz) {
  std::vector<float> xyz = c.ground_truth_points();
  for (size_t i = 2; i < xyz.size(); i += 3) xyz[i] += dz;
  return xyz;
}

TEST(RunReconstruction, ScoredWithTheAteAlignment) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.types = {ds::SensorType::GtTrajectory, ds::SensorType::GtPointCloud};
  dt::write_sample(dir / "s.spseq", spec);
  const ds::Container c = ds::Container::open(dir / "s.spseq");
  ASSERT_EQ(c.ground_truth_points().size(), 120u);
  // The estimate's frame is 0.5 m below the model's: the alignment lifts it back.
  slamperf::cloud::write_ply_vertices(slamperf::run::estimated_cloud_file(dir.path(), "a"),
                                      sample_cloud_lifted(c, -0.5f + 0.01f));
  nlohmann::json block = block_with_alignment({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1});
  add_reconstruction(c, dir.path(), "a", block);
  ASSERT_TRUE(block.contains("rer")) << block.dump();
  EXPECT_NEAR(block["rer"]["mean"].get<double>(), 0.01, 1e-6);
  EXPECT_EQ(block["rer"]["within_2cm"], 1.0);
  EXPECT_EQ(block["rer"]["points"], 40);
  EXPECT_NEAR(block["completeness"]["median"].get<double>(), 0.01, 1e-6);
  EXPECT_FALSE(block.contains("rer_error"));
}

TEST(RunReconstruction, ReasonWhenItCannotBeScoredAndNothingWithoutACloud) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.types = {ds::SensorType::GtTrajectory, ds::SensorType::GtPointCloud};
  dt::write_sample(dir / "s.spseq", spec);
  const ds::Container c = ds::Container::open(dir / "s.spseq");

  nlohmann::json block = {{"alias", "a"}, {"accuracy_error", "no pose was estimated"}};
  add_reconstruction(c, dir.path(), "a", block);  // no a.ply: the plugin returned no cloud
  EXPECT_FALSE(block.contains("rer") || block.contains("rer_error")) << block.dump();

  slamperf::cloud::write_ply_vertices(dir / "a.ply", sample_cloud_lifted(c, 0));
  add_reconstruction(c, dir.path(), "a", block);
  EXPECT_EQ(block["rer_error"], "no trajectory alignment to map the cloud with (no pose was estimated)");
  EXPECT_FALSE(block.contains("rer"));

  std::ofstream(dir / "b.ply") << "not a ply\n";
  nlohmann::json b = block_with_alignment({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  add_reconstruction(c, dir.path(), "b", b);
  EXPECT_NE(b.value("rer_error", std::string()).find("b.ply:1: not a PLY file"), std::string::npos) << b.dump();

  // A dataset without a ground-truth cloud: the cloud is not scored at all.
  spec.types = {ds::SensorType::GtTrajectory};
  dt::write_sample(dir / "t.spseq", spec);
  nlohmann::json t = block_with_alignment({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  add_reconstruction(ds::Container::open(dir / "t.spseq"), dir.path(), "a", t);
  EXPECT_FALSE(t.contains("rer") || t.contains("rer_error")) << t.dump();
}

}  // namespace
