// sparse-orb end to end through the CLI: `slamperf generate` (the room with Kinect noise, 60
// frames: the whole sweep, up to 8 cm and 4.6 degrees a frame) -> `slamperf run` at default
// parameters -> frame statuses, phases, and the ATE of the part it tracks now (the first 36
// frames; it loses the track around frame 40, see docs/sparse-orb.md) through `slamperf eval`;
// and a parameter combination the extractor cannot run with, refused at init.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace fs = std::filesystem;
using slamperf::test::run_slamperf;
using slamperf::test::TempDir;

namespace {

constexpr int kFrames = 60;
constexpr int kTrackedFrames = 36;  // what the tracker holds now; the goal is all kFrames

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

TEST(SparseOrbRun, TracksTheFirstPartOfTheRoomWithKinectNoiseToASubCentimetreAte) {
  TempDir dir;
  const fs::path seq = generate_room(dir);
  const fs::path out = dir / "results";
  auto r = run_slamperf("run -i " + q(seq) + " -a sparse-orb --frame-timeout 600 -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto* a = algorithm(summary, "sparse-orb");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ((*a)["status"], "ok") << (*a)["error"];
  EXPECT_EQ((*a)["frames"]["processed"], kFrames);
  for (const char* phase : {"extraction", "stereo-matching", "tracking", "local-mapping"})
    EXPECT_TRUE((*a)["phases"].contains(phase)) << phase;

  // Every frame of the tracked part is OK.
  std::ifstream frames(out / "frames.csv");
  std::string line, header;
  std::getline(frames, header);
  size_t status_column = 0;
  {
    std::istringstream h(header);
    std::string name;
    for (size_t c = 0; std::getline(h, name, ','); ++c)
      if (name == "status") status_column = c;
  }
  ASSERT_GT(status_column, 0u) << header;
  std::vector<std::string> status;
  while (std::getline(frames, line)) {
    std::istringstream l(line);
    std::string field;
    for (size_t c = 0; std::getline(l, field, ','); ++c)
      if (c == status_column) status.push_back(field);
  }
  ASSERT_EQ(status.size(), size_t(kFrames));
  for (int i = 0; i < kTrackedFrames; ++i) EXPECT_EQ(status[size_t(i)], "ok") << "frame " << i;

  // ATE of the tracked part against the ground truth.
  r = run_slamperf("export-gt " + q(seq) + " -o " + q(dir / "gt.tum"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream est(out / "sparse-orb.tum");
  std::ofstream part(dir / "tracked.tum");
  int poses = 0;
  while (std::getline(est, line) && poses < kTrackedFrames)
    if (!line.empty() && line[0] != '#') {
      part << line << "\n";
      ++poses;
    }
  part.close();
  ASSERT_EQ(poses, kTrackedFrames);
  r = run_slamperf("eval --ref " + q(dir / "gt.tum") + " --est " + q(dir / "tracked.tum") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto eval = nlohmann::json::parse(r.out);
  EXPECT_EQ(eval["n"], kTrackedFrames);
  const double ate = eval["ape"]["rmse"].get<double>();
  EXPECT_LE(ate, 0.01);
  std::printf("[ sparse-orb ] kinect noise, first %d of %d frames: ATE RMSE %.3f mm, %d lost in all\n",
              kTrackedFrames, kFrames, ate * 1e3, (*a)["frames"]["lost"].get<int>());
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
