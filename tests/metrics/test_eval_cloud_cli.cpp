// `slamperf eval-cloud` end to end: known offsets, the alignment of a run's summary.json, the
// table, and every bad input as one line with exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "runner/cloud/ply_writer.h"
#include "tests/support/test_support.h"

namespace {

using slamperf::test::run_slamperf;
using slamperf::test::TempDir;

std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

// A z = 0 grid 5 cm apart, offset by (dx, dy, dz), scaled by `scale` first.
std::vector<float> plane(float dx, float dy, float dz, float scale = 1) {
  std::vector<float> xyz;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      xyz.insert(xyz.end(), {scale * 0.05f * static_cast<float>(i) + dx, scale * 0.05f * static_cast<float>(j) + dy, dz});
  return xyz;
}

// A summary.json of two algorithms, `mapped` with the alignment p -> 2 p + (1, 0, 0).
void write_summary(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const nlohmann::json sim3 = {{"type", "sim3"}, {"scale", 2.0},
                               {"matrix", {2, 0, 0, 1, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1}}};
  const nlohmann::json summary = {
      {"schema_version", 1},
      {"algorithms",
       {{{"alias", "mapped"}, {"ate", {{"rmse", 0.0}, {"alignment", sim3}}}},
        {{"alias", "broken"}, {"accuracy_error", "no pose was estimated"}}}}};
  write(dir / "summary.json", summary.dump());
}

nlohmann::json run_json(const std::string& args) {
  const auto r = run_slamperf("eval-cloud --json " + args);
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

// Exactly one line on stderr containing `expected`, exit 2, nothing on stdout.
void expect_one_line_error(const std::string& args, const std::string& expected) {
  const auto r = run_slamperf("eval-cloud " + args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(EvalCloudCli, ShiftedCloudWithoutAlignment) {
  TempDir dir;
  slamperf::cloud::write_ply_vertices(dir / "model.ply", plane(0, 0, 0));
  slamperf::cloud::write_ply_vertices(dir / "est.ply", plane(0, 0, 0.01f));
  const auto j = run_json("--ref " + q(dir / "model.ply") + " --est " + q(dir / "est.ply"));
  EXPECT_NEAR(j["rer"]["mean"].get<double>(), 0.01, 1e-6);
  EXPECT_NEAR(j["rer"]["median"].get<double>(), 0.01, 1e-6);
  EXPECT_EQ(j["rer"]["within_2cm"], 1.0);
  EXPECT_EQ(j["rer"]["points"], 900);
  EXPECT_NEAR(j["completeness"]["rmse"].get<double>(), 0.01, 1e-6);
  EXPECT_EQ(j["alignment"]["type"], "none");

  const auto table = run_slamperf("eval-cloud --ref " + q(dir / "model.ply") + " --est " + q(dir / "est.ply"));
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("rer (est->gt)         900       900     10.000     10.000     10.000"), std::string::npos)
      << table.out;
}

TEST(EvalCloudCli, AlignmentFromARunDirectory) {
  TempDir dir;
  write_summary(dir / "run");
  slamperf::cloud::write_ply_vertices(dir / "model.ply", plane(1, 0, 0, 2));  // 2 p + (1, 0, 0)
  slamperf::cloud::write_ply_vertices(dir / "run" / "mapped.ply", plane(0, 0, 0));
  // The alias comes from the file name, or --alias; summary.json itself works as well.
  for (const std::string& from : {q(dir / "run"), q(dir / "run") + " --alias mapped", q(dir / "run" / "summary.json")}) {
    const auto j = run_json("--ref " + q(dir / "model.ply") + " --est " + q(dir / "run" / "mapped.ply") +
                            " --align-from " + from);
    EXPECT_LT(j["rer"]["mean"].get<double>(), 1e-6) << from;
    EXPECT_LT(j["completeness"]["mean"].get<double>(), 1e-6) << from;
    EXPECT_EQ(j["alignment"]["type"], "sim3");
    EXPECT_EQ(j["alignment"]["alias"], "mapped");
  }
  // Unaligned, the clouds are apart.
  const auto raw = run_json("--ref " + q(dir / "model.ply") + " --est " + q(dir / "run" / "mapped.ply"));
  EXPECT_GT(raw["rer"]["mean"].get<double>(), 0.1);
}

TEST(EvalCloudCli, BadInputIsOneLineAndExitTwo) {
  TempDir dir;
  slamperf::cloud::write_ply_vertices(dir / "model.ply", plane(0, 0, 0));
  write(dir / "empty.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                           "property float z\nend_header\n");
  write(dir / "bad.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                         "property float z\nend_header\n1 2 3\n1 two 3\n");
  write(dir / "nan.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                         "property float z\nend_header\nnan nan nan\n");
  write_summary(dir / "run");
  slamperf::cloud::write_ply_vertices(dir / "run" / "broken.ply", plane(0, 0, 0));
  const std::string model = " --ref " + q(dir / "model.ply");

  expect_one_line_error(model + " --est " + q(dir / "missing.ply"), "missing.ply: cannot open PLY file");
  expect_one_line_error("--ref " + q(dir / "missing.ply") + " --est " + q(dir / "model.ply"), "missing.ply: cannot open");
  expect_one_line_error(model + " --est " + q(dir / "empty.ply"), "empty.ply: the point cloud has no vertices");
  expect_one_line_error(model + " --est " + q(dir / "bad.ply"), "bad.ply:9: malformed or missing value of 'y'");
  expect_one_line_error(model + " --est " + q(dir / "nan.ply"), "the estimated cloud has no finite point");
  expect_one_line_error(model + " --est " + q(dir / "model.ply") + " --align-from " + q(dir / "nowhere"),
                        "nowhere: cannot open");
  expect_one_line_error(model + " --est " + q(dir / "run" / "broken.ply") + " --align-from " + q(dir / "run"),
                        "algorithm 'broken' has no trajectory alignment (no pose was estimated)");
  expect_one_line_error(model + " --est " + q(dir / "model.ply") + " --align-from " + q(dir / "run"),
                        "name one with --alias");
  expect_one_line_error(model + " --est " + q(dir / "model.ply") + " --align-from " + q(dir / "run") + " --alias x",
                        "no algorithm 'x' (algorithms: mapped, broken)");
  expect_one_line_error(model + " --est " + q(dir / "model.ply") + " --alias mapped", "--alias needs --align-from");
  expect_one_line_error(model, "est");
  expect_one_line_error(model + " --est " + q(dir / "model.ply") + " stray", "unexpected argument 'stray'");
}

}  // namespace
