// kfusion-cpp runs unchanged on directory inputs: a TUM-layout and an ICL-NUIM-layout directory
// (built from the real TUM frame in ../shared/data/tum_single_frame, a static camera) are given
// straight to `slamperf run -i <dir>`, which converts them on the fly.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using slamperf::test::run_slamperf;
using slamperf::test::shared_data;
using slamperf::test::TempDir;

namespace {

constexpr const char* kFrameDir = "tum_single_frame/examples/test_data/RGBD/other_formats";
constexpr int kFrames = 8;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

void copy_frame(const fs::path& dir, const std::string& name) {
  fs::create_directories(dir / "rgb");
  fs::create_directories(dir / "depth");
  fs::copy_file(shared_data() / kFrameDir / "TUM_color.png", dir / "rgb" / (name + ".png"));
  fs::copy_file(shared_data() / kFrameDir / "TUM_depth.png", dir / "depth" / (name + ".png"));
}

// TUM RGB-D: rgb.txt, depth.txt, groundtruth.txt; the directory name selects fr3's intrinsics.
void make_tum_layout(const fs::path& dir) {
  std::string rgb = "# color images\n# timestamp filename\n";
  std::string depth = "# depth maps\n# timestamp filename\n";
  std::string gt = "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n";
  for (int i = 0; i < kFrames; ++i) {
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "1341841278.%06d", 100000 + i * 33333);
    copy_frame(dir, stamp);
    rgb += std::string(stamp) + " rgb/" + stamp + ".png\n";
    depth += std::string(stamp) + " depth/" + stamp + ".png\n";
    gt += std::string(stamp) + " 1.0 2.0 1.5 0 0 0 1\n";
  }
  write_text(dir / "rgb.txt", rgb);
  write_text(dir / "depth.txt", depth);
  write_text(dir / "groundtruth.txt", gt);
}

// ICL-NUIM (TUM-compatible PNG version): associations.txt and <name>.gt.freiburg, frame indices.
void make_iclnuim_layout(const fs::path& dir) {
  std::string assoc, gt;
  for (int i = 0; i < kFrames; ++i) {
    const std::string n = std::to_string(i);
    copy_frame(dir, n);
    assoc += n + " depth/" + n + ".png " + n + " rgb/" + n + ".png\n";
    gt += n + " 0.1 -0.2 -2.25 0 0 0 1\n";
  }
  write_text(dir / "associations.txt", assoc);
  write_text(dir / "livingRoom2.gt.freiburg", gt);
}

void run_on_directory(const fs::path& dir, const fs::path& cache, const std::string& layout) {
  const fs::path out = dir.parent_path() / (dir.filename().string() + "-results");
  // Half-size compute (320x240) keeps the 640x480 frames quick.
  auto r = run_slamperf("run -i " + q(dir) + " -a kfusion-cpp -p kfusion-cpp.compute-size-ratio=2 -o " +
                        q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ifstream sin(out / "summary.json");
  const auto summary = nlohmann::json::parse(sin);
  EXPECT_EQ(summary["status"], "ok");
  ASSERT_EQ(summary["algorithms"].size(), 1u);
  const auto& a = summary["algorithms"][0];
  EXPECT_EQ(a["status"], "ok") << a["error"];
  EXPECT_EQ(a["frames"]["processed"], kFrames);
  EXPECT_EQ(a["frames"]["lost"], 0);
  EXPECT_EQ(a["sensor_set"], nlohmann::json::array({"depth"})) << a["sensor_set"];
  std::ifstream min(out / "manifest.json");
  const auto manifest = nlohmann::json::parse(min);
  EXPECT_EQ(manifest["dataset"]["source_directory"].get<std::string>(), dir.string());
  // The converted container lands in the (test's own) cache, named after the layout.
  bool cached = false;
  for (const auto& e : fs::recursive_directory_iterator(cache))
    cached |= e.path().filename().string().starts_with(layout + "-");
  EXPECT_TRUE(cached) << "no " << layout << "-*.spseq under " << cache;
}

class KFusionLayouts : public ::testing::Test {
 protected:
  void SetUp() override {
    ::setenv("XDG_CACHE_HOME", cache_.path().c_str(), 1);  // keep conversions out of ~/.cache
  }
  TempDir cache_;
  TempDir data_;
};

}  // namespace

TEST_F(KFusionLayouts, TumDirectory) {
  SLAMPERF_REQUIRE_SHARED_DATA(kFrameDir);
  const fs::path dir = data_ / "rgbd_dataset_freiburg3_static";
  make_tum_layout(dir);
  run_on_directory(dir, cache_.path(), "tum");
}

TEST_F(KFusionLayouts, IclNuimDirectory) {
  SLAMPERF_REQUIRE_SHARED_DATA(kFrameDir);
  const fs::path dir = data_ / "living_room_traj2_frei_png";
  make_iclnuim_layout(dir);
  run_on_directory(dir, cache_.path(), "iclnuim");
}
