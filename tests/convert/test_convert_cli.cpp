// `slamperf convert` end to end: summary and warning lines, option handling (unknown,
// repeated, order), compression choices, and one-line errors with the right exit codes.
#include <gtest/gtest.h>

#include "runner/dataset/container.h"
#include "tests/convert/convert_test_helpers.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::convert::test;
using slamperf::dataset::Container;
using slamperf::test::run_slamperf;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
fs::path mav0() { return slamperf::test::shared_data() / "euroc_micro_v101/mav0"; }

size_t count_lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

void make_tum(const fs::path& dir) {
  fs::create_directories(dir / "rgb");
  fs::create_directories(dir / "depth");
  fs::copy_file(tum_color_png(), dir / "rgb/1.0.png");
  fs::copy_file(tum_color_png(), dir / "rgb/1.1.png");
  fs::copy_file(tum_depth_png(), dir / "depth/1.01.png");
  fs::copy_file(tum_depth_png(), dir / "depth/1.09.png");
  write_text(dir / "rgb.txt", "# rgb\n1.0 rgb/1.0.png\n1.1 rgb/1.1.png\n");
  write_text(dir / "depth.txt", "# depth\n1.01 depth/1.01.png\n1.09 depth/1.09.png\n");
}

}  // namespace

TEST(ConvertCli, EurocSummaryAndMissingImageWarning) {
  SLAMPERF_REQUIRE_SHARED_DATA("euroc_micro_v101");
  slamperf::test::TempDir tmp;
  auto r = run_slamperf("convert euroc " + q(mav0()) + " -o " + q(tmp / "e.spseq"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "slamperf convert: warning: " + (mav0() / "cam1/data.csv").string() +
                       ": 4 of 99 listed images are missing in " + (mav0() / "cam1/data").string() + "; skipped\n");
  EXPECT_EQ(r.out.find("wrote " + (tmp / "e.spseq").string() +
                       ": cam0 95, cam1 95, groundtruth 2895, imu0 29120 frames (4 skipped) in "),
            0u)
      << r.out;
  Container c = Container::open(tmp / "e.spseq");
  bool has_command_line = false;
  for (const auto& [k, v] : c.metadata())
    if (k == "command-line") has_command_line = v.find("convert euroc") != std::string::npos;
  EXPECT_TRUE(has_command_line);
}

TEST(ConvertCli, OptionOrderDoesNotMatterAndCompressionIsLossless) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  slamperf::test::TempDir tmp;
  make_tum(tmp / "seq");
  auto a = run_slamperf("convert tum " + q(tmp / "seq") + " --camera fr2 --compression none -o " + q(tmp / "a.spseq"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  auto b = run_slamperf("convert tum -o " + q(tmp / "b.spseq") + " --compression zstd --camera fr2 " + q(tmp / "seq"));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(a.out.find("depth 2, rgb 2 frames"), std::string::npos) << a.out;
  Container ca = Container::open(tmp / "a.spseq"), cb = Container::open(tmp / "b.spseq");
  EXPECT_EQ(timestamps_of(ca, "rgb"), timestamps_of(cb, "rgb"));
  EXPECT_EQ(payload_of(ca, "depth", 1), payload_of(cb, "depth", 1));
  EXPECT_EQ(payload_of(ca, "rgb", 0), payload_of(cb, "rgb", 0));
  EXPECT_EQ(sensor_named(cb, "rgb")->camera.fx, 520.908620);
  EXPECT_LT(fs::file_size(tmp / "b.spseq"), fs::file_size(tmp / "a.spseq"));
  auto d = run_slamperf("convert tum " + q(tmp / "seq") + " --camera fr2 -o " + q(tmp / "d.spseq"));
  ASSERT_EQ(d.exit_code, 0) << d.err;  // default lz4
  EXPECT_EQ(payload_of(Container::open(tmp / "d.spseq"), "depth", 0), payload_of(ca, "depth", 0));
}

TEST(ConvertCli, TumAccelerometerShowsInInfoWithoutAGyroscope) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  slamperf::test::TempDir tmp;
  make_tum(tmp / "seq");
  write_text(tmp / "seq/accelerometer.txt", "# accelerometer\n# timestamp ax ay az\n1.00 -0.05 -9.40 -1.81\n1.01 -0.04 -9.43 -1.79\n");
  auto r = run_slamperf("convert tum " + q(tmp / "seq") + " --camera fr1 -o " + q(tmp / "a.spseq"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto text = run_slamperf("info " + q(tmp / "a.spseq"));
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("accelerometer (accelerometer, schema 1): 2 frames"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("accelerometer only (no gyroscope)"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("(imu,"), std::string::npos) << text.out;
  auto json = run_slamperf("info --json " + q(tmp / "a.spseq"));
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_NE(json.out.find("\"type\": \"accelerometer\""), std::string::npos) << json.out;
  EXPECT_NE(json.out.find("\"gyroscope\": false"), std::string::npos) << json.out;
  // Offered as what it is: a plugin that needs an IMU is not given the accelerometer.
  auto run = run_slamperf("run -i " + q(tmp / "a.spseq") + " -a test-stereo-imu -o " + q(tmp / "out"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("offers rgb+depth+accelerometer but"), std::string::npos) << run.err;
}

TEST(ConvertCli, UsageErrorsExitTwoWithOneLine) {
  slamperf::test::TempDir tmp;
  const std::string out = " -o " + q(tmp / "x.spseq");
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {"convert tum " + q(tmp.path()) + out + " --bogus", "unknown option '--bogus'"},
      {"convert tum " + q(tmp.path()) + out + " -o " + q(tmp / "y"), "option '--output' given more than once"},
      {"convert tum " + q(tmp.path()) + " " + q(tmp.path()) + out, "unexpected argument '" + tmp.path().string() + "'"},
      {"convert tum " + q(tmp.path()), "missing required option '--output'"},
      {"convert lidar " + q(tmp.path()) + out, "unknown format 'lidar'"},
      {"convert euroc " + q(tmp.path()) + out + " --compression lzma", "lzma"},
      {"convert tum " + q(tmp.path()) + out + " --camera fr9", "unknown TUM camera 'fr9'"},
      {"convert rgbd-folder --color a --depth b --intrinsics 1,2,3 --depth-scale 1000" + out, "expected 4 values"},
      {"convert rgbd-folder --color a --depth b --intrinsics 1,2,3,4 --depth-scale 1000 --rate 30 --timestamps t" + out,
       "--rate and --timestamps exclude each other"},
      {"convert rgbd-folder --color a --depth b --intrinsics 1,2,3,4" + out, "missing required option '--depth-scale'"},
      {"convert rgbd-folder --color a --depth b --intrinsics 1,2,3,4 --depth-scale 1 --groundtruth g --gt-format csv" + out,
       "csv"},
  };
  for (const auto& c : cases) {
    auto r = run_slamperf(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1u) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(tmp / "x.spseq"));
}

TEST(ConvertCli, BadInputExitsOneNamingTheFile) {
  slamperf::test::TempDir tmp;
  auto r = run_slamperf("convert euroc " + q(tmp / "missing") + " -o " + q(tmp / "x.spseq"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "slamperf convert: error: " + (tmp / "missing").string() + ": EuRoC directory not found\n");
  r = run_slamperf("convert iclnuim " + q(tmp.path()) + " -o " + q(tmp / "x.spseq"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "slamperf convert: error: " + tmp.path().string() +
                       ": no associations.txt (ICL-NUIM TUM-compatible layout)\n");
  auto help = run_slamperf("convert --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("rgbd-folder --color DIR"), std::string::npos);
  help = run_slamperf("convert tum --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--max-diff"), std::string::npos);
}
