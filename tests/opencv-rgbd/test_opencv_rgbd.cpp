// opencv-rgbd end to end: generated room -> slamperf run -> summary.json accuracy.
#include <nlohmann/json.hpp>

#include <fstream>

#include "tests/support/summary_json.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using slamperf::test::run_slamperf;
using slamperf::test::TempDir;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// One small noise-free room shared by the tests of this file.
const fs::path& room() {
  static TempDir* dir = new TempDir();  // kept for the whole test program
  static const fs::path file = dir->path() / "room.spseq";
  if (!fs::exists(file)) {
    auto r = run_slamperf("generate -o " + q(file) + " --frames 90 --size 320x240");
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  return file;
}

}  // namespace

TEST(OpenCvRgbd, TracksTheGeneratedRoomWithEveryGeometricMethod) {
  TempDir out;
  auto r = run_slamperf("run -i " + q(room()) +
                        " -a opencv-rgbd=rgbdicp -a opencv-rgbd=icp -p icp.method=icp -o " +
                        q(out.path()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out / "summary.json");
  auto summary = nlohmann::json::parse(in);
  for (auto [alias, limit_m] : {std::pair{"rgbdicp", 0.01}, std::pair{"icp", 0.02}}) {
    const auto* a = slamperf::test::summary_algorithm(summary, alias);
    ASSERT_NE(a, nullptr) << alias;
    EXPECT_EQ((*a)["status"], "ok") << alias;
    EXPECT_EQ((*a)["frames"]["processed"], 90) << alias;
    EXPECT_EQ((*a)["frames"]["lost"], 0) << alias;
    EXPECT_LT((*a)["ate"]["rmse"].get<double>(), limit_m) << alias;
    EXPECT_EQ((*a)["ate"]["alignment"]["type"], "se3") << alias;
    EXPECT_TRUE((*a)["phases"].contains("tracking")) << alias;
  }
  // Both phases the plugin declares are columns of its phases file.
  std::string header;
  std::getline(std::ifstream(out / "rgbdicp.phases.csv") >> std::ws, header);
  EXPECT_NE(header.find("phase_preprocessing_s"), std::string::npos) << header;
  EXPECT_NE(header.find("phase_tracking_s"), std::string::npos) << header;
}

TEST(OpenCvRgbd, DeclaresItsParametersAndRejectsBadValues) {
  auto r = run_slamperf("params opencv-rgbd");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* p : {"method", "max-depth", "iterations", "keyframe-translation"})
    EXPECT_NE(r.out.find(p), std::string::npos) << p << "\n" << r.out;
  TempDir out;
  r = run_slamperf("run -i " + q(room()) + " -a opencv-rgbd -p opencv-rgbd.method=orb -o " +
                   q(out.path()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("method"), std::string::npos) << r.err;
}
