// Relocalisation end to end through the CLI: the generated room (Kinect noise, 60 frames: the
// whole sweep) with its camera frames 25-32 cut out, so the camera jumps by about 25 cm and 25
// degrees between two frames. The motion model's prediction is then far off and tracking from
// it ends at a wrong pose; the tracker relocalises and the trajectory after the jump stays
// right. Without relocalisation (a `reloc-min-inliers` no frame reaches) it does not.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "runner/dataset/container.h"
#include "tests/support/summary_json.h"
#include "tests/support/test_support.h"

namespace {

namespace fs = std::filesystem;
namespace dataset = slamperf::dataset;
using slamperf::test::run_slamperf;
using slamperf::test::TempDir;

constexpr int kFrames = 60, kFirstCut = 25, kCut = 8;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// `in` without its camera frames [first, first + count) (the ground truth stays whole): the
// camera jumps from frame first - 1 to frame first + count.
void cut_frames(const fs::path& in, const fs::path& out, int first, int count) {
  const auto c = dataset::Container::open(in);
  const dataset::SensorDesc* rgb = c.find_sensor(dataset::SensorType::Rgb);
  ASSERT_NE(rgb, nullptr);
  const auto rgb_frames = c.frames_of(rgb->id);
  ASSERT_GT(rgb_frames.size(), static_cast<size_t>(first + count));
  const int64_t from = c.frame(rgb_frames[static_cast<size_t>(first)]).timestamp_ns;
  const int64_t to = c.frame(rgb_frames[static_cast<size_t>(first + count)]).timestamp_ns;
  dataset::ContainerWriter w(out);
  for (const dataset::SensorDesc& s : c.sensors()) ASSERT_EQ(w.add_sensor(s), s.id);
  std::vector<uint8_t> scratch;
  for (size_t i = 0; i < c.frame_count(); ++i) {
    const dataset::FrameEntry& e = c.frame(i);
    const dataset::SensorType type = c.sensors()[e.sensor_id].type;
    const bool camera = type == dataset::SensorType::Rgb || type == dataset::SensorType::Grey ||
                        type == dataset::SensorType::Depth;
    if (camera && e.timestamp_ns >= from && e.timestamp_ns < to) continue;
    w.add_frame(e.sensor_id, e.timestamp_ns, c.read(i, scratch));
  }
  w.finish();
}

// Runs sparse-orb on `seq` with `options`; returns its summary entry (null when there is none).
nlohmann::json run(const TempDir& dir, const fs::path& seq, const std::string& options) {
  const fs::path out = dir / "results";
  const auto r = run_slamperf("run --overwrite -i " + q(seq) + " -a sparse-orb -p sparse-orb.threads=1 --frame-timeout 600 " + options +
                              " -o " + q(out));
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto* a = slamperf::test::summary_algorithm(summary, "sparse-orb");
  if (!a) ADD_FAILURE() << "no sparse-orb in the summary";
  return a ? *a : nlohmann::json();
}

TEST(SparseOrbRelocalisation, TheTrackerRelocalisesAfterTheCameraJumps) {
  TempDir dir;
  const fs::path room = dir / "room.spseq", cut = dir / "cut.spseq";
  const auto g = run_slamperf("generate -o " + q(room) + " --frames " + std::to_string(kFrames) +
                              " --gt-points 0 --noise kinect --compression none");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  cut_frames(room, cut, kFirstCut, kCut);

  const auto a = run(dir, cut, "");
  ASSERT_TRUE(a.contains("ate")) << a.dump();
  EXPECT_EQ(a["status"], "ok") << a["error"];
  EXPECT_EQ(a["frames"]["processed"], kFrames - kCut);
  EXPECT_EQ(a["frames"]["lost"], 0);
  const double ate = a["ate"]["rmse"].get<double>();
  EXPECT_LE(ate, 0.01);
  std::printf("[ sparse-orb ] room with frames %d-%d cut: ATE RMSE %.2f mm\n", kFirstCut, kFirstCut + kCut - 1,
              ate * 1e3);

  // The same without relocalisation: the pose tracked from the prediction is kept, some
  // 38 degrees off, and everything after it with it.
  const auto b = run(dir, cut, "-p sparse-orb.reloc-min-inliers=10000");
  ASSERT_TRUE(b.contains("ate")) << b.dump();
  const double ate_without = b["ate"]["rmse"].get<double>();
  EXPECT_GE(ate_without, 0.05);
  std::printf("[ sparse-orb ] the same without relocalisation: ATE RMSE %.2f mm\n", ate_without * 1e3);
}

}  // namespace
