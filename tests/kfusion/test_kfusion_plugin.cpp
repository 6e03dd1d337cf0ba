// kfusion-cpp / kfusion-opencl through the C ABI: descriptor, parameters, bad input,
// phases, status, a short sequence and the PLY surface.
#include "tests/kfusion/opencl_under_emulation.h"
#include "tests/kfusion/sequence_run.h"

#include "tests/support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <fstream>

namespace slamperf::test {
namespace {

std::vector<std::string> built_plugins() {
  std::vector<std::string> out;
  const char* dir = std::getenv("SLAMPERF_PLUGIN_PATH");
  for (const char* name : {"kfusion-cpp", "kfusion-opencl"})
    if (dir && std::filesystem::exists(std::filesystem::path(dir) / (std::string("lib") + name + ".so")))
      out.emplace_back(name);
  return out;
}

class KFusionPlugin : public ::testing::TestWithParam<std::string> {};

TEST_P(KFusionPlugin, DeclaresSlambenchParametersWithDefaults) {
  PluginHarness h(GetParam());
  EXPECT_EQ(std::string(h.descriptor().name), GetParam());
  ASSERT_TRUE(h.configure({}));
  const auto& p = h.params();
  const std::map<std::string, std::string> defaults = {
      {"compute-size-ratio", "1"}, {"integration-rate", "2"}, {"tracking-rate", "1"},
      {"icp-threshold", "1e-05"},  {"mu", "0.1"},             {"volume-size", "8,8,8"},
      {"volume-resolution", "256,256,256"}, {"pyramid-levels", "10,5,4"},
      {"initial-position", "0.5,0.5,0.5"}};
  for (const auto& [name, def] : defaults) {
    ASSERT_TRUE(p.count(name)) << name;
    EXPECT_EQ(p.at(name).default_value, def) << name;
  }
  EXPECT_EQ(p.at("compute-size-ratio").choices, "1|2|4|8");
  EXPECT_EQ(p.at("volume-resolution").choices, "64|128|256|512");
}

TEST_P(KFusionPlugin, InitRejectsMissingDepthAndIndivisibleSizes) {
  {
    PluginHarness h(GetParam());
    ASSERT_TRUE(h.configure({}));
    slamperf_sensor_info rgb = depth_sensor_info(SceneCamera{});
    rgb.type = SLAMPERF_SENSOR_RGB;
    EXPECT_FALSE(h.init({rgb}));
    ASSERT_FALSE(h.logs().empty());
    EXPECT_NE(h.logs().back().find("needs a depth sensor"), std::string::npos) << h.logs().back();
  }
  {
    PluginHarness h(GetParam());
    ASSERT_TRUE(h.configure({{"compute-size-ratio", "8"}}));
    EXPECT_FALSE(h.init({depth_sensor_info(SceneCamera{})}));  // 320x240 is not divisible by 32
    EXPECT_NE(h.logs().back().find("not divisible"), std::string::npos) << h.logs().back();
  }
  {
    PluginHarness h(GetParam());
    ASSERT_TRUE(h.configure({}));
    slamperf_sensor_info s = depth_sensor_info(SceneCamera{});
    s.camera.depth_scale = 0;
    EXPECT_FALSE(h.init({s}));
    EXPECT_NE(h.logs().back().find("depth_scale"), std::string::npos) << h.logs().back();
  }
}

TEST_P(KFusionPlugin, RejectsAFrameOfTheWrongSize) {
  SLAMPERF_SKIP_OPENCL_UNDER_EMULATION(GetParam());
  SequenceOptions opt;
  opt.frames = 1;
  const SyntheticSequence seq = make_room_sequence(opt);
  PluginHarness h(GetParam());
  ASSERT_TRUE(h.configure({{"volume-resolution", "64,64,64"}}));
  ASSERT_TRUE(h.init({depth_sensor_info(seq.camera)}));
  slamperf_frame f = depth_frame(seq, 0);
  f.width = 160;
  EXPECT_FALSE(h.feed(f));
  EXPECT_NE(h.logs().back().find("does not match"), std::string::npos) << h.logs().back();
}

// Quick tier: 40 frames at 320x240, 128^3, must track every frame and write a PLY.
TEST_P(KFusionPlugin, TracksAShortSweepAndWritesTheSurface) {
  SLAMPERF_SKIP_OPENCL_UNDER_EMULATION(GetParam());
  SequenceOptions opt;
  opt.frames = 40;
  const SyntheticSequence seq = make_room_sequence(opt);
  // The whole sweep in 40 frames: 3 cm and 0.6 deg per frame, faster than the long run.
  TempDir out;
  const SequenceRun run = run_sequence(GetParam(), seq,
                                       {{"volume-resolution", "128,128,128"}, {"integration-rate", "1"}},
                                       true, out.path().string());
  EXPECT_EQ(lost_frames(run), 0);
  EXPECT_LE(ate_rmse(seq, run), 0.02);
  EXPECT_TRUE(run.poses.front().isIdentity(1e-9));
  // Every phase except rendering (off by default) ran once per frame; integration every frame.
  ASSERT_EQ(run.phases.size(), 5u);
  EXPECT_EQ(run.phases[0].name, "preprocessing");
  EXPECT_EQ(run.phases[0].count, 40);
  EXPECT_EQ(run.phases[1].count, 40);
  EXPECT_EQ(run.phases[2].count, 40);
  EXPECT_EQ(run.phases[3].count, 40);
  EXPECT_EQ(run.phases[4].count, 0);
  const std::filesystem::path ply = out / "kfusion-surface.ply";
  ASSERT_TRUE(std::filesystem::exists(ply));
  const std::string text = read_file(ply);
  const std::string header = "element vertex " + std::to_string(run.cloud.size() / 3) + "\n";
  EXPECT_NE(text.find(header), std::string::npos);
  const size_t body = text.find("end_header\n") + 11;
  EXPECT_EQ(text.size() - body, run.cloud.size() * sizeof(float));
  EXPECT_LE(cloud_error(seq, run.cloud).median_m, 0.015);
}

// The first camera is placed at initial-position x volume-size: a smaller volume alone must not
// leave it near (or outside) the volume's far corner, where nothing it sees can be fused (with
// the camera at 4,4,4 m, as volume-direction had it, 39 of these 40 frames are lost).
TEST(KFusionPluginCli, FirstCameraFollowsTheVolumeSize) {
  slamperf::test::TempDir dir;
  const std::string seq = (dir / "room.spseq").string(), out = (dir / "results").string();
  auto r = slamperf::test::run_slamperf("generate -o '" + seq + "' --frames 40 --size 320x240 --gt-points 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> plugins = {"kfusion-cpp"};
  if (slamperf::test::opencl_missing_under_emulation().empty()) plugins.push_back("kfusion-opencl");
  std::string args;
  for (const auto& p : plugins) args += " -a " + p + " -p " + p + ".volume-size=4.8";
  r = slamperf::test::run_slamperf("run -i '" + seq + "'" + args + " --frame-timeout 600 -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "results" / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  ASSERT_EQ(summary["algorithms"].size(), plugins.size());
  for (const auto& a : summary["algorithms"]) {
    EXPECT_EQ(a["frames"]["lost"], 0) << a["alias"];
    EXPECT_TRUE(a["warnings"].empty()) << a["warnings"];
  }
}

TEST_P(KFusionPlugin, ReportsLostWhenTheDepthStopsMatchingTheModel) {
  SLAMPERF_SKIP_OPENCL_UNDER_EMULATION(GetParam());
  SequenceOptions opt;
  opt.frames = 8;
  opt.sweep_fraction = 8.0 / 300;  // the long sweep's speed
  SyntheticSequence seq = make_room_sequence(opt);
  // From frame 5 on, the camera "sees" a flat wall 1 m away: ICP cannot align it.
  for (size_t i = 5; i < seq.depth.size(); ++i)
    std::fill(seq.depth[i].begin(), seq.depth[i].end(), static_cast<uint16_t>(5000));
  const SequenceRun run = run_sequence(GetParam(), seq, {{"volume-resolution", "128,128,128"}}, false);
  for (size_t i = 0; i < 5; ++i) EXPECT_EQ(run.status[i], SLAMPERF_TRACKING_OK) << i;
  EXPECT_EQ(run.status[6], SLAMPERF_TRACKING_LOST);
  // A lost frame keeps the last good pose.
  EXPECT_TRUE(run.poses[7].isApprox(run.poses[4], 1e-12));
}

TEST_P(KFusionPlugin, RendersEveryNthFrameWhenAsked) {
  SLAMPERF_SKIP_OPENCL_UNDER_EMULATION(GetParam());
  SequenceOptions opt;
  opt.frames = 5;
  opt.sweep_fraction = 5.0 / 300;
  const SyntheticSequence seq = make_room_sequence(opt);
  PluginHarness h(GetParam());
  ASSERT_TRUE(h.configure({{"volume-resolution", "128,128,128"}, {"render", "true"}, {"rendering-rate", "2"}}));
  ASSERT_TRUE(h.init({depth_sensor_info(seq.camera)}));
  int rendered = 0;
  for (size_t i = 0; i < seq.depth.size(); ++i) {
    ASSERT_TRUE(h.feed(depth_frame(seq, i)));
    if (h.outputs().debug_rgb) {
      ++rendered;
      EXPECT_EQ(h.outputs().debug_width, 320u);
      size_t lit = 0;
      for (size_t p = 0; p < 320 * 240; ++p) lit += h.outputs().debug_rgb[3 * p] > 0;
      EXPECT_GT(lit, 320u * 240u / 2);
    }
  }
  EXPECT_EQ(rendered, 3);  // frames 0, 2, 4
  EXPECT_EQ(h.phases()[4].count, 3);
}

// kfusion-opencl's `icp-on-device` (default on): the ICP loop solved on the device gives the
// host loop's poses over a sweep, to far below the back-ends' 1 mm agreement; the log says which
// ran.
TEST(KFusionOpencl, IcpLoopOnTheDeviceTracksLikeTheHostLoop) {
  const std::vector<std::string> built = built_plugins();
  if (std::find(built.begin(), built.end(), "kfusion-opencl") == built.end())
    GTEST_SKIP() << "kfusion-opencl is not built";
  SLAMPERF_SKIP_OPENCL_UNDER_EMULATION("kfusion-opencl");
  SequenceOptions opt;
  opt.frames = 20;
  opt.sweep_fraction = 20.0 / 300;  // the long sweep's speed
  const SyntheticSequence seq = make_room_sequence(opt);
  const std::map<std::string, std::string> base = {{"volume-resolution", "128,128,128"}, {"integration-rate", "1"}};
  std::map<std::string, std::string> host = base;
  host["icp-on-device"] = "false";
  const SequenceRun on_device = run_sequence("kfusion-opencl", seq, base, false);
  const SequenceRun on_host = run_sequence("kfusion-opencl", seq, host, false);
  const auto logged = [](const SequenceRun& r, const std::string& what) {
    return std::any_of(r.logs.begin(), r.logs.end(), [&](const std::string& l) { return l.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(logged(on_host, "ICP loop on the host"));
  if (!logged(on_device, "ICP loop on the device")) GTEST_SKIP() << "the OpenCL device has no fp64";
  EXPECT_EQ(lost_frames(on_device), 0);
  EXPECT_EQ(lost_frames(on_host), 0);
  const PoseDifference d = max_pose_difference(on_device, on_host);
  EXPECT_LE(d.max_translation_m, 1e-6);
  EXPECT_LE(d.max_rotation_deg, 1e-4);
  EXPECT_LE(ate_rmse(seq, on_device), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Backends, KFusionPlugin, ::testing::ValuesIn(built_plugins()),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace slamperf::test
