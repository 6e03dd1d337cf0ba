// kfusion end to end: `slamperf generate` (the generator's room, noise-free and Kinect noise,
// 300 frames at 320x240) -> one `slamperf run` with both back-ends at default parameters ->
// ATE and lost frames from summary.json, per-frame back-end agreement from the <alias>.tum files.
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "tests/kfusion/opencl_under_emulation.h"
#include "tests/support/summary_json.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using slamperf::test::run_slamperf;
using slamperf::test::TempDir;

namespace {

constexpr int kFrames = 300;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

struct TumPose {
  std::string stamp;  // kept as text: both files write the same dataset timestamps
  Eigen::Vector3d t;
  Eigen::Quaterniond q;
};

std::vector<TumPose> read_tum(const fs::path& file) {
  std::vector<TumPose> poses;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    TumPose p;
    double qx, qy, qz, qw;
    s >> p.stamp >> p.t.x() >> p.t.y() >> p.t.z() >> qx >> qy >> qz >> qw;
    EXPECT_TRUE(bool(s)) << file << ": bad line '" << line << "'";
    p.q = Eigen::Quaterniond(qw, qx, qy, qz).normalized();
    poses.push_back(p);
  }
  return poses;
}

// Generates the sequence, runs both back-ends in one `slamperf run`, checks accuracy and agreement.
void run_both_backends(const std::string& noise, double ate_limit_m) {
  TempDir dir;
  const fs::path seq = dir / "room.spseq";
  auto r = run_slamperf("generate -o " + q(seq) + " --frames " + std::to_string(kFrames) +
                        " --size 320x240 --gt-points 0 --noise " + noise);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const fs::path out = dir / "results";
  // Under qemu-user with a sysroot without an OpenCL driver, kfusion-cpp alone is run and checked.
  const std::string no_opencl = slamperf::test::opencl_missing_under_emulation();
  std::vector<std::string> aliases = {"kfusion-cpp"};
  if (no_opencl.empty()) aliases.push_back("kfusion-opencl");
  // A generous per-call timeout: the machine may be loaded, and PoCL compiles kernels at init.
  std::string algos;
  for (const std::string& alias : aliases) algos += " -a " + alias;
  r = run_slamperf("run -i " + q(seq) + algos + " --frame-timeout 600 -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["status"], "ok");
  for (const std::string& alias : aliases) {
    const auto* a = slamperf::test::summary_algorithm(summary, alias);
    ASSERT_NE(a, nullptr) << alias;
    EXPECT_EQ((*a)["status"], "ok") << alias << ": " << (*a)["error"];
    EXPECT_EQ((*a)["frames"]["processed"], kFrames) << alias;
    EXPECT_EQ((*a)["frames"]["lost"], 0) << alias;
    ASSERT_TRUE(a->contains("ate")) << alias << ": " << a->dump();
    const double ate = (*a)["ate"]["rmse"].get<double>();
    EXPECT_LE(ate, ate_limit_m) << alias;
    EXPECT_EQ((*a)["ate"]["n"], kFrames) << alias;
    for (const char* phase : {"preprocessing", "tracking", "integration", "raycasting"})
      EXPECT_TRUE((*a)["phases"].contains(phase)) << alias << " " << phase;
    std::printf("[ kfusion ] %s noise=%s: ATE RMSE %.3f mm, fps %.2f\n", alias.c_str(),
                noise.c_str(), ate * 1e3, (*a)["fps"].get<double>());
  }

  if (!no_opencl.empty())
    GTEST_SKIP() << "kfusion-cpp checked; kfusion-opencl and the back-ends' agreement not: " << no_opencl;

  // Per-frame agreement of the two back-ends over the whole sequence.
  const auto cpp = read_tum(out / "kfusion-cpp.tum");
  const auto ocl = read_tum(out / "kfusion-opencl.tum");
  ASSERT_EQ(cpp.size(), size_t(kFrames));
  ASSERT_EQ(ocl.size(), size_t(kFrames));
  double max_dt = 0, max_dr_deg = 0;
  for (size_t i = 0; i < cpp.size(); ++i) {
    ASSERT_EQ(cpp[i].stamp, ocl[i].stamp) << "line " << i;
    max_dt = std::max(max_dt, (cpp[i].t - ocl[i].t).norm());
    max_dr_deg = std::max(max_dr_deg, Eigen::AngleAxisd(cpp[i].q.inverse() * ocl[i].q).angle() * 180 / M_PI);
  }
  std::printf("[ kfusion ] noise=%s: back-ends differ by at most %.4f mm / %.4f deg\n", noise.c_str(),
              max_dt * 1e3, max_dr_deg);
  EXPECT_LE(max_dt, 1e-3);
  EXPECT_LE(max_dr_deg, 0.1);
}

}  // namespace

TEST(KFusionRun, BothBackEndsOnTheNoiseFreeRoom) { run_both_backends("none", 0.01); }

TEST(KFusionRun, BothBackEndsOnTheRoomWithKinectNoise) { run_both_backends("kinect", 0.02); }
