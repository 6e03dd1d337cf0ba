// sparse-orb-opencl end to end through the CLI, beside sparse-orb on the same generated room:
// both track every frame, and since their extractors agree the trajectories are the same; a
// device choice that matches nothing fails init naming it. Skips, saying why, where the plugin
// finds no OpenCL platform.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/summary_json.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using slamperf::test::run_slamperf;
using slamperf::test::TempDir;

namespace {

constexpr int kFrames = 30;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

const nlohmann::json& entry(const nlohmann::json& summary, const std::string& alias) {
  if (const nlohmann::json* block = slamperf::test::summary_algorithm(summary, alias)) return *block;
  throw std::runtime_error("no '" + alias + "' in summary.json");
}

std::vector<std::vector<double>> read_tum(const fs::path& file) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> v;
    for (double x; s >> x;) v.push_back(x);
    rows.push_back(v);
  }
  return rows;
}

}  // namespace

TEST(SparseOrbOpenclRun, TracksLikeSparseOrbOnTheSameRoom) {
  TempDir dir;
  const fs::path seq = dir / "room.spseq";
  auto r = run_slamperf("generate -o " + quoted(seq) + " --frames " + std::to_string(kFrames) +
                        " --size 320x240 --gt-points 0 --noise kinect");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir / "results";
  // threads=1: the local BA inline, so both give the same trajectory for the same features.
  r = run_slamperf("run -i " + quoted(seq) + " -a sparse-orb -a sparse-orb-opencl -p sparse-orb.threads=1 " +
                   "-p sparse-orb-opencl.threads=1 --frame-timeout 600 -o " + quoted(out));
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto& gpu = entry(summary, "sparse-orb-opencl");
  const std::string error = gpu.contains("error") ? gpu["error"].dump() : "";
  if (error.find("no OpenCL platform") != std::string::npos) GTEST_SKIP() << "sparse-orb-opencl: " << error;
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  for (const char* alias : {"sparse-orb", "sparse-orb-opencl"}) {
    const auto& a = entry(summary, alias);
    EXPECT_EQ(a["status"], "ok") << alias << ": " << a["error"];
    EXPECT_EQ(a["frames"]["processed"], kFrames) << alias;
    EXPECT_EQ(a["frames"]["lost"], 0) << alias;
    EXPECT_TRUE(a["phases"].contains("extraction")) << alias;
  }
  EXPECT_GT(gpu["memory"]["gpu_peak_bytes"].get<int64_t>(), 1 << 20) << "device buffers reported";
  const auto cpu_poses = read_tum(out / "sparse-orb.tum"), gpu_poses = read_tum(out / "sparse-orb-opencl.tum");
  ASSERT_EQ(cpu_poses.size(), static_cast<size_t>(kFrames));
  ASSERT_EQ(gpu_poses.size(), cpu_poses.size());
  double worst = 0;
  for (size_t i = 0; i < cpu_poses.size(); ++i) {
    ASSERT_EQ(cpu_poses[i].size(), 8u);
    ASSERT_EQ(gpu_poses[i].size(), 8u);
    EXPECT_EQ(cpu_poses[i][0], gpu_poses[i][0]) << "timestamps of frame " << i;
    for (size_t k = 1; k < 4; ++k) worst = std::max(worst, std::abs(cpu_poses[i][k] - gpu_poses[i][k]));
  }
  // Identical features give identical tracking; the bound leaves room for the angles' float rounding.
  EXPECT_LE(worst, 1e-4) << "metres, largest position difference between the back-ends";
  std::printf("[ sparse-orb-opencl ] %d frames: positions within %.3g m of sparse-orb's\n", kFrames, worst);
}

TEST(SparseOrbOpenclRun, ADeviceMatchingNothingFailsAtInitNamingIt) {
  TempDir dir;
  const fs::path seq = dir / "tiny.spseq";
  auto r = run_slamperf("generate -o " + quoted(seq) + " --frames 2 --size 320x240 --gt-points 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir / "results";
  r = run_slamperf("run -i " + quoted(seq) + " -a sparse-orb-opencl -p sparse-orb-opencl.opencl-device=no-such-device -o " +
                   quoted(out));
  EXPECT_EQ(r.exit_code, 3) << r.err << r.out;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  const std::string error = entry(summary, "sparse-orb-opencl")["error"].dump();
  if (error.find("no OpenCL platform") != std::string::npos) GTEST_SKIP() << "sparse-orb-opencl: " << error;
  EXPECT_NE(error.find("opencl-device='no-such-device'"), std::string::npos) << error;
}
