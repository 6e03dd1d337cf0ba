// sparse-orb end to end through the CLI: `slamperf generate` (the room with Kinect noise, 60
// frames: the whole sweep, up to 8 cm and 4.6 degrees a frame) -> `slamperf run` at default
// parameters -> no lost frame, ATE and phases from summary.json; and a parameter combination
// the extractor cannot run with, refused at init.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>

#include "support/test_support.h"

namespace fs = std::filesystem;
using slamperf::test::run_slamperf;
using slamperf::test::TempDir;

namespace {

constexpr int kFrames = 60;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

const nlohmann::json* algorithm(const nlohmann::json& summary, const std::string& alias) {
  for (const auto& a : summary["algorithms"])
    if (a["alias"] == alias) return &a;
  return nullptr;
}

fs::path generate_room(const TempDir& dir) {
  const fs::path seq = dir / "room.spseq";
  const auto r = run_slamperf("generate -o " + q(seq) + " --frames " + std::to_string(kFrames) +
                              " --gt-points 0 --noise kinect");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return seq;
}

}  // namespace

TEST(SparseOrbRun, TracksTheRoomWithKinectNoiseToASubCentimetreAteWithoutLosingAFrame) {
  TempDir dir;
  const fs::path seq = generate_room(dir);
  const fs::path out = dir / "results";
  const auto r = run_slamperf("run -i " + q(seq) + " -a sparse-orb --frame-timeout 600 -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto* a = algorithm(summary, "sparse-orb");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ((*a)["status"], "ok") << (*a)["error"];
  EXPECT_EQ((*a)["frames"]["processed"], kFrames);
  EXPECT_EQ((*a)["frames"]["lost"], 0);
  EXPECT_EQ((*a)["frames"]["initialising"], 0);
  ASSERT_TRUE(a->contains("ate")) << a->dump();
  EXPECT_EQ((*a)["ate"]["n"], kFrames);
  const double ate = (*a)["ate"]["rmse"].get<double>();
  EXPECT_LE(ate, 0.01);
  for (const char* phase : {"extraction", "stereo-matching", "tracking", "local-mapping"})
    EXPECT_TRUE((*a)["phases"].contains(phase)) << phase;
  std::printf("[ sparse-orb ] kinect noise, %d frames: ATE RMSE %.3f mm, fps %.2f\n", kFrames, ate * 1e3,
              (*a)["fps"].get<double>());
}

TEST(SparseOrbRun, AFallbackThresholdAboveTheThresholdFailsAtInitNamingBoth) {
  TempDir dir;
  const fs::path seq = dir / "tiny.spseq";
  auto r = run_slamperf("generate -o " + q(seq) + " --frames 2 --size 320x240 --gt-points 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir / "results";
  r = run_slamperf("run -i " + q(seq) + " -a sparse-orb -p sparse-orb.fast-threshold=10 "
                   "-p sparse-orb.fast-min-threshold=12 -o " + q(out));
  EXPECT_EQ(r.exit_code, 3) << r.err << r.out;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto* a = algorithm(summary, "sparse-orb");
  ASSERT_NE(a, nullptr);
  EXPECT_NE((*a)["status"], "ok");
  const std::string error = (*a)["error"].dump();
  EXPECT_NE(error.find("fast-min-threshold"), std::string::npos) << error;
  EXPECT_NE(error.find("fast-threshold"), std::string::npos) << error;
}
