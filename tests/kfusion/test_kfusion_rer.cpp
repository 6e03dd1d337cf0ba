// The reconstruction error end to end: kfusion-cpp on a generated room -> `slamperf run`
// scores its final cloud against the sequence's ground-truth cloud (summary.json "rer",
// "completeness", the cloud as <alias>.ply), and `slamperf eval-cloud` on the exported model,
// that cloud and the run's alignment gives the same numbers. Without a ground-truth cloud in
// the sequence no cloud is extracted.
#include <nlohmann/json.hpp>

#include <fstream>

#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using slamperf::test::run_slamperf;
using slamperf::test::TempDir;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(KFusionReconstructionError, RunScoresTheFinalCloudAndEvalCloudAgrees) {
  TempDir dir;
  const fs::path seq = dir / "room.spseq";
  // 100 frames: the sweep is then slow enough for kfusion to track (at 20 it loses frames) and
  // long enough for the ATE's SE(3) fit, which maps the cloud, to be well conditioned.
  auto r = run_slamperf("generate -o " + q(seq) + " --frames 100 --size 320x240 --gt-points 100000");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir / "results";
  r = run_slamperf("run -i " + q(seq) + " -a kfusion-cpp --frame-timeout 600 -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto summary = read_json(out / "summary.json");
  const auto& a = summary["algorithms"][0];
  ASSERT_TRUE(a.contains("rer")) << a.dump();
  ASSERT_TRUE(a.contains("completeness")) << a.dump();
  EXPECT_TRUE(fs::exists(out / "kfusion-cpp.ply"));
  const auto& rer = a["rer"];
  // The model is sampled ~3.4 cm apart: a perfect surface is ~1.3 cm from its nearest sample
  // on average (measured: mean 14.9 mm, 99.9 % within 5 cm, at an ATE of 8.7 mm).
  EXPECT_LT(rer["mean"].get<double>(), 0.025) << rer.dump();
  EXPECT_GT(rer["within_5cm"].get<double>(), 0.95) << rer.dump();
  EXPECT_GT(rer["points"].get<int64_t>(), 10000) << rer.dump();
  EXPECT_EQ(rer["n"], rer["points"]);
  // The sweep sees part of the room: much of the model is far from the reconstruction.
  EXPECT_GT(a["completeness"]["mean"].get<double>(), rer["mean"].get<double>()) << a["completeness"].dump();
  std::printf("[ kfusion ] rer mean %.2f mm, median %.2f mm, within 2 cm %.1f %%; completeness mean %.1f mm\n",
              rer["mean"].get<double>() * 1e3, rer["median"].get<double>() * 1e3,
              rer["within_2cm"].get<double>() * 100, a["completeness"]["mean"].get<double>() * 1e3);

  r = run_slamperf("export-gt " + q(seq) + " --cloud " + q(dir / "model.ply"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_slamperf("eval-cloud --json --ref " + q(dir / "model.ply") + " --est " + q(out / "kfusion-cpp.ply") +
                   " --align-from " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* block : {"rer", "completeness"})
    for (const char* key : {"mean", "median", "rmse", "within_1cm", "within_2cm", "within_5cm", "n", "points"})
      EXPECT_EQ(j[block][key], a[block][key]) << block << "." << key;
  EXPECT_EQ(j["alignment"]["matrix"], a["ate"]["alignment"]["matrix"]);
}

TEST(KFusionReconstructionError, NoGroundTruthCloudNoExtraction) {
  TempDir dir;
  const fs::path seq = dir / "room.spseq";
  auto r = run_slamperf("generate -o " + q(seq) + " --frames 3 --size 320x240 --gt-points 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir / "results";
  r = run_slamperf("run -i " + q(seq) + " -a kfusion-cpp --frame-timeout 600 -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ofstream(out / "kfusion-cpp.ply") << "a cloud of an earlier run\n";
  r = run_slamperf("run -i " + q(seq) + " -a kfusion-cpp --frame-timeout 600 --overwrite -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto summary = read_json(out / "summary.json");
  const auto& a = summary["algorithms"][0];
  EXPECT_FALSE(a.contains("rer")) << a.dump();
  EXPECT_FALSE(a.contains("rer_error")) << a.dump();
  EXPECT_FALSE(fs::exists(out / "kfusion-cpp.ply"));  // the stale one is gone, no new one
}

}  // namespace
