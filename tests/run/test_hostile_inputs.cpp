// Result files and the conversion cache facing hostile inputs: strings that are not UTF-8, and
// dataset directories whose content is the same but whose conversion is not.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "runner/run/json_file.h"
#include "runner/run/run_session.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;

TEST(HostileInputs, JsonWithBytesThatAreNotUtf8IsWrittenWithThoseBytesEscaped) {
  slamperf::test::TempDir tmp;
  const nlohmann::json value = {
      {"path", "/data/caf\xe9/seq"}, {"param", "\xff\\\xfe"}, {"ok", "caf\xc3\xa9 a\\b"}};
  ASSERT_NO_THROW(slamperf::run::write_json_atomic(tmp / "manifest.json", value));
  EXPECT_FALSE(fs::exists(tmp / "manifest.json.tmp"));
  const auto back = nlohmann::json::parse(slamperf::test::read_file(tmp / "manifest.json"));
  EXPECT_EQ(back["path"], "/data/caf\\xe9/seq");
  EXPECT_EQ(back["param"], "\\xff\\\\\\xfe");  // the backslash doubled: \xNN is always an escape
  EXPECT_EQ(back["ok"], "caf\xc3\xa9 a\\b");      // valid UTF-8: as it was
}

TEST(HostileInputs, ConversionCacheKeyCoversTheDirectoryItself) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  slamperf::test::TempDir tmp;
  const fs::path pngs = slamperf::test::shared_data() / "tum_single_frame/examples/test_data/RGBD/other_formats";
  // Same files, sizes and times; the name picks the camera (fr1 or fr2 intrinsics).
  for (const char* name : {"rgbd_dataset_freiburg1_x", "rgbd_dataset_freiburg2_x"}) {
    const fs::path dir = tmp / name;
    fs::create_directories(dir / "rgb");
    fs::create_directories(dir / "depth");
    fs::copy_file(pngs / "TUM_color.png", dir / "rgb/1.0.png");
    fs::copy_file(pngs / "TUM_depth.png", dir / "depth/1.0.png");
    fs::last_write_time(dir / "rgb/1.0.png", fs::file_time_type{});
    fs::last_write_time(dir / "depth/1.0.png", fs::file_time_type{});
    std::ofstream(dir / "rgb.txt") << "1.0 rgb/1.0.png\n";
    std::ofstream(dir / "depth.txt") << "1.0 depth/1.0.png\n";
    fs::last_write_time(dir / "rgb.txt", fs::file_time_type{});
    fs::last_write_time(dir / "depth.txt", fs::file_time_type{});
  }
  ASSERT_EQ(slamperf::run::directory_content_key(tmp / "rgbd_dataset_freiburg1_x"),
            slamperf::run::directory_content_key(tmp / "rgbd_dataset_freiburg2_x"));
  ::setenv("XDG_CACHE_HOME", (tmp / "cache").c_str(), 1);
  nlohmann::json first, second;
  const fs::path a = slamperf::run::resolve_input(tmp / "rgbd_dataset_freiburg1_x", tmp / "out", first);
  const fs::path b = slamperf::run::resolve_input(tmp / "rgbd_dataset_freiburg2_x", tmp / "out", second);
  ::unsetenv("XDG_CACHE_HOME");
  EXPECT_NE(a, b);
  EXPECT_FALSE(second["cache_hit"].get<bool>());
}
