// sparse-orb end to end through the CLI: `slamperf generate` (the room with Kinect noise, 60
// frames: the whole sweep, up to 8 cm and 4.6 degrees a frame) -> `slamperf run` at default
// parameters (the mapping thread) -> no lost frame, ATE and phases from summary.json; the
// other runs with threads=1 (deterministic): the same room seen by the
// generator's stereo pair (30 frames), and its left camera alone (monocular, 90 frames, and
// the default slow 300-frame sweep against the 3 cm goal); the
// real EuRoC V1_01 excerpt converted and run stereo
// (skipped without the shared sample data); and a parameter combination the extractor cannot
// run with, refused at init.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "runner/cloud/ply_reader.h"
#include "tests/support/summary_json.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using slamperf::test::run_slamperf;
using slamperf::test::TempDir;

namespace {

constexpr int kFrames = 60;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

fs::path generate_room(const TempDir& dir) {
  const fs::path seq = dir / "room.spseq";
  const auto r = run_slamperf("generate -o " + q(seq) + " --frames " + std::to_string(kFrames) +
                              " --gt-points 0 --noise kinect");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return seq;
}

// Runs sparse-orb alone on `seq` with `options` (and threads=1), expects `exit_code`, and returns
// its summary.json entry (null when there is none).
nlohmann::json run_entry(const TempDir& dir, const fs::path& seq, const std::string& options, int exit_code) {
  const fs::path out = dir / "results";
  // threads=1: the local BA inline, so each run of a sequence gives the same trajectory.
  const auto r = run_slamperf("run -i " + q(seq) + " -a sparse-orb -p sparse-orb.threads=1 " + options + " -o " + q(out));
  EXPECT_EQ(r.exit_code, exit_code) << r.err << r.out;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto* a = slamperf::test::summary_algorithm(summary, "sparse-orb");
  if (!a) ADD_FAILURE() << "no sparse-orb in the summary";
  return a ? *a : nlohmann::json();
}

// Tracks `seq`; checks no frame was lost or initialising and that the four phases were reported.
nlohmann::json run_tracked(const TempDir& dir, const fs::path& seq, int frames) {
  const auto a = run_entry(dir, seq, "--frame-timeout 600", 0);
  if (a.is_null()) return a;
  EXPECT_EQ(a["status"], "ok") << a["error"];
  EXPECT_EQ(a["frames"]["processed"], frames);
  EXPECT_EQ(a["frames"]["lost"], 0);
  EXPECT_EQ(a["frames"]["initialising"], 0);
  for (const char* phase : {"extraction", "stereo-matching", "tracking", "local-mapping"})
    EXPECT_TRUE(a["phases"].contains(phase)) << phase;
  return a;
}

// Expects sparse-orb to fail at init (exit status 3) and returns its error.
std::string init_error(const TempDir& dir, const fs::path& seq, const std::string& options) {
  const auto a = run_entry(dir, seq, options, 3);
  if (a.is_null()) return {};
  EXPECT_NE(a["status"], "ok");
  return a["error"].dump();
}

}  // namespace

TEST(SparseOrbRun, TracksTheGeneratedStereoPairToASubCentimetreAte) {
  constexpr int kStereoFrames = 30;  // the whole sweep, twice as fast as the RGB-D test's
  TempDir dir;
  const fs::path seq = dir / "stereo.spseq";
  const auto g = run_slamperf("generate -o " + q(seq) + " --frames " + std::to_string(kStereoFrames) +
                              " --gt-points 0 --noise kinect --stereo");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const auto a = run_tracked(dir, seq, kStereoFrames);
  ASSERT_TRUE(a.contains("ate")) << a.dump();
  // The stereo set is preferred over RGB-D, which the sequence offers too.
  EXPECT_EQ(a["sensor_set"], nlohmann::json({"grey", "stereo"}));
  EXPECT_EQ(a["sensors"], nlohmann::json({"cam0", "cam1"}));
  const double ate = a["ate"]["rmse"].get<double>();
  EXPECT_LE(ate, 0.01);
  std::printf("[ sparse-orb ] generated stereo, %d frames: ATE RMSE %.3f mm\n", kStereoFrames, ate * 1e3);
}

TEST(SparseOrbRun, TracksTheGeneratedRoomMonocularlyWithSim3AteUnderFourCentimetres) {
  // One grey camera of the stereo room (90 frames: about 2.2 cm and 1.9 degrees a frame). The
  // map starts from two views, so the first frames are initialising; none may be lost after.
  constexpr int kMonoFrames = 90;
  TempDir dir;
  const fs::path seq = dir / "mono.spseq";
  const auto g = run_slamperf("generate -o " + q(seq) + " --frames " + std::to_string(kMonoFrames) +
                              " --gt-points 0 --noise kinect --stereo");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const auto a = run_entry(dir, seq, "--sensors sparse-orb=cam0 --frame-timeout 600", 0);
  ASSERT_FALSE(a.is_null());
  EXPECT_EQ(a["status"], "ok") << a["error"];
  EXPECT_EQ(a["sensor_set"], nlohmann::json({"grey"}));
  EXPECT_EQ(a["frames"]["processed"], kMonoFrames);
  EXPECT_EQ(a["frames"]["lost"], 0);
  const int initialising = a["frames"]["initialising"].get<int>();
  EXPECT_GE(initialising, 1);  // two views are needed
  EXPECT_LE(initialising, 20);
  ASSERT_TRUE(a.contains("ate")) << a.dump();
  EXPECT_EQ(a["ate"]["alignment"]["type"], "sim3");
  const double ate = a["ate"]["rmse"].get<double>();
  EXPECT_LE(ate, 0.04);
  std::printf("[ sparse-orb ] generated room, cam0 monocular, %d frames (%d initialising): ATE RMSE %.1f mm\n",
              kMonoFrames, initialising, ate * 1e3);
  // The RGB camera alone is monocular too.
  const auto rgb = run_entry(dir, seq, "--sensors sparse-orb=rgb --frames 20 --overwrite", 0);
  ASSERT_FALSE(rgb.is_null());
  EXPECT_EQ(rgb["status"], "ok") << rgb["error"];
  EXPECT_EQ(rgb["sensor_set"], nlohmann::json({"rgb"}));
  EXPECT_EQ(rgb["frames"]["lost"], 0);
  EXPECT_LT(rgb["frames"]["initialising"].get<int>(), 20);
}

TEST(SparseOrbRun, MeetsTheThreeCentimetreGoalMonocularlyOnTheDefaultSlowSweep) {
  // The generator's default 300 frames: the same sweep at a fifth of the speed, the case where
  // the monocular scale drifts (see docs/sparse-orb.md, Monocular). The goal: Sim(3) ATE <= 3 cm.
  TempDir dir;
  const fs::path seq = dir / "slow.spseq";
  const auto g = run_slamperf("generate -o " + q(seq) + " --gt-points 0 --noise kinect --stereo");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const auto a = run_entry(dir, seq, "--sensors sparse-orb=cam0 --frame-timeout 600", 0);
  ASSERT_FALSE(a.is_null());
  EXPECT_EQ(a["status"], "ok") << a["error"];
  EXPECT_EQ(a["frames"]["processed"], 300);
  EXPECT_EQ(a["frames"]["lost"], 0);
  EXPECT_LE(a["frames"]["initialising"].get<int>(), 40);
  ASSERT_TRUE(a.contains("ate")) << a.dump();
  const double ate = a["ate"]["rmse"].get<double>();
  EXPECT_LE(ate, 0.03);
  std::printf("[ sparse-orb ] generated room, cam0 monocular, 300 frames: ATE RMSE %.1f mm\n", ate * 1e3);
}

TEST(SparseOrbRun, TracksTheEurocExcerptInStereoWithoutLosingAFrame) {
  SLAMPERF_REQUIRE_SHARED_DATA("euroc_micro_v101");
  TempDir dir;
  const fs::path seq = dir / "euroc.spseq";
  const auto c = run_slamperf("convert euroc " + q(slamperf::test::shared_data() / "euroc_micro_v101") + " -o " +
                              q(seq) + " --compression none");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto a = run_tracked(dir, seq, 95);
  ASSERT_TRUE(a.contains("ate")) << a.dump();
  EXPECT_EQ(a["sensor_set"], nlohmann::json({"grey", "stereo"}));
  const double ate = a["ate"]["rmse"].get<double>();
  EXPECT_LE(ate, 0.05);
  std::printf("[ sparse-orb ] EuRoC V1_01 excerpt, 95 frames: ATE RMSE %.3f mm\n", ate * 1e3);
}

TEST(SparseOrbRun, AStereoPairAtOnePositionIsRefusedAtInitNamingBothCameras) {
  // The EuRoC excerpt with cam1's calibration file replaced by cam0's: two cameras in one
  // place (zero baseline). The images are linked, not copied.
  SLAMPERF_REQUIRE_SHARED_DATA("euroc_micro_v101");
  TempDir dir;
  const fs::path src = slamperf::test::shared_data() / "euroc_micro_v101/mav0";
  const fs::path mav0 = dir / "mav0";
  fs::create_directories(mav0 / "cam1");
  for (const char* entry : {"cam0", "imu0", "state_groundtruth_estimate0", "body.yaml"})
    if (fs::exists(src / entry)) fs::create_symlink(src / entry, mav0 / entry);
  fs::create_directory_symlink(src / "cam1/data", mav0 / "cam1/data");
  fs::create_symlink(src / "cam1/data.csv", mav0 / "cam1/data.csv");
  fs::copy_file(src / "cam0/sensor.yaml", mav0 / "cam1/sensor.yaml");
  const fs::path seq = dir / "coincident.spseq";
  const auto r = run_slamperf("convert euroc " + q(mav0) + " -o " + q(seq) + " --compression none");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string error = init_error(dir, seq, "--frames 2");
  EXPECT_NE(error.find("stereo rectification impossible"), std::string::npos) << error;
  EXPECT_NE(error.find("'cam0' and 'cam1' are at the same position"), std::string::npos) << error;
}

TEST(SparseOrbRun, TracksTheRoomWithKinectNoiseToASubCentimetreAteWithoutLosingAFrame) {
  TempDir dir;
  const fs::path seq = generate_room(dir);
  const fs::path out = dir / "results";
  const auto r = run_slamperf("run -i " + q(seq) + " -a sparse-orb --frame-timeout 600 -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto* a = slamperf::test::summary_algorithm(summary, "sparse-orb");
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
  // threads=2 (the default): local BA in the mapping thread, its time a concurrent phase of the
  // frames that made the keyframes.
  EXPECT_EQ((*a)["phases"]["local-mapping"]["concurrent"], true) << (*a)["phases"].dump();
  EXPECT_GT((*a)["phases"]["local-mapping"].value("concurrent_s", 0.0), 0.0);
  EXPECT_EQ((*a)["phases"]["tracking"]["concurrent"], false);
  EXPECT_EQ((*a)["concurrent_unfinished"], 0);
  std::istringstream concurrent(slamperf::test::read_file(out / "sparse-orb.concurrent.csv"));
  std::string row;
  std::getline(concurrent, row);
  EXPECT_EQ(row, "frame,phase,seconds");
  int rows = 0;
  while (std::getline(concurrent, row)) {
    EXPECT_EQ(row.substr(row.find(',')), ",local-mapping" + row.substr(row.rfind(','))) << row;
    ++rows;
  }
  EXPECT_GT(rows, 10);
  // The sparse map, in the output directory: points on the generated room's walls and objects.
  const auto xyz = slamperf::cloud::read_ply_vertices(out / "sparse-orb-map.ply");
  EXPECT_GT(xyz.size() / 3, 1000u);
  for (float c : xyz) ASSERT_TRUE(std::isfinite(c) && std::abs(c) < 10) << c;
  std::printf("[ sparse-orb ] kinect noise, %d frames: ATE RMSE %.3f mm, fps %.2f\n", kFrames, ate * 1e3,
              (*a)["fps"].get<double>());
}

TEST(SparseOrbRun, TheMapFileIsNamedByCloudFileAndNotWrittenWhenItIsEmpty) {
  TempDir dir;
  const fs::path seq = dir / "tiny.spseq";
  const auto r = run_slamperf("generate -o " + q(seq) + " --frames 2 --size 320x240 --gt-points 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  run_entry(dir, seq, "-p sparse-orb.cloud-file=map.ply", 0);
  EXPECT_FALSE(slamperf::cloud::read_ply_vertices(dir / "results" / "map.ply").empty());
  EXPECT_FALSE(fs::exists(dir / "results" / "sparse-orb-map.ply"));
  fs::remove_all(dir / "results");
  run_entry(dir, seq, "-p sparse-orb.cloud-file=", 0);
  for (const auto& entry : fs::directory_iterator(dir / "results"))
    EXPECT_NE(entry.path().extension(), ".ply") << entry.path();
  fs::remove_all(dir / "results");
  const std::string error = init_error(dir, seq, "-p sparse-orb.cloud-file=maps/map.ply");
  EXPECT_NE(error.find("parameter 'cloud-file' must be a plain file name"), std::string::npos) << error;
}

TEST(SparseOrbRun, AFallbackThresholdAboveTheThresholdFailsAtInitNamingBoth) {
  TempDir dir;
  const fs::path seq = dir / "tiny.spseq";
  const auto r = run_slamperf("generate -o " + q(seq) + " --frames 2 --size 320x240 --gt-points 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string error =
      init_error(dir, seq, "-p sparse-orb.fast-threshold=10 -p sparse-orb.fast-min-threshold=12");
  EXPECT_NE(error.find("fast-min-threshold"), std::string::npos) << error;
  EXPECT_NE(error.find("fast-threshold"), std::string::npos) << error;
}
