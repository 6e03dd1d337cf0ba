// `slamperf generate` through the real executable: output, options, bad input.
#include <gtest/gtest.h>

#include "runner/dataset/container.h"
#include "tests/support/test_support.h"

using slamperf::dataset::Container;
using slamperf::dataset::SensorType;
using slamperf::test::run_slamperf;
using slamperf::test::TempDir;

namespace {
int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }
}  // namespace

TEST(GenerateCommand, WritesTheRequestedSequence) {
  TempDir tmp;
  const auto out = (tmp / "room.spseq").string();
  auto r = run_slamperf("generate --frames 4 --size 64x48 --stereo --imu --gt-points 1000 --seed 9 "
                        "--noise kinect --trajectory orbit -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4 frames 64x48"), std::string::npos) << r.out;
  const Container c = Container::open(out);
  const auto* rgb = c.find_sensor(SensorType::Rgb);
  ASSERT_NE(rgb, nullptr);
  EXPECT_EQ(rgb->camera.width, 64u);
  EXPECT_EQ(rgb->camera.fx, 525.0 * 64 / 640);
  EXPECT_EQ(c.frames_of(rgb->id).size(), 4u);
  EXPECT_NE(c.find_sensor(SensorType::Grey, 1), nullptr);
  EXPECT_NE(c.find_sensor(SensorType::Imu), nullptr);
  EXPECT_NE(c.find_sensor(SensorType::GtPointCloud), nullptr);
}

TEST(GenerateCommand, OptionOrderDoesNotMatter) {
  TempDir tmp;
  auto a = run_slamperf("generate -o '" + (tmp / "a").string() + "' --frames 2 --size 32x24 --gt-points 0 --seed 3");
  auto b = run_slamperf("generate --seed 3 --gt-points 0 --size 32x24 --frames 2 -o '" + (tmp / "b").string() + "'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_TRUE(slamperf::test::read_file(tmp / "a") == slamperf::test::read_file(tmp / "b"));
}

TEST(GenerateCommand, BadOptionsGiveOneLineAndFail) {
  TempDir tmp;
  const std::string out = " -o '" + (tmp / "x.spseq").string() + "'";
  struct Case {
    std::string args, expected;
  };
  for (const Case& c : std::vector<Case>{
           {"--frames 0" + out, "--frames"},
           {"--trajectory spiral" + out, "unknown trajectory 'spiral'"},
           {"--noise salt" + out, "--noise"},
           {"--size 640" + out, "--size"},
           {"--compression brotli" + out, "--compression"},
           {"--frames 2 --frames 3" + out, "frames"},
           {"--no-such-option" + out, "no-such-option"},
           {"--frames 2", "output"},
       }) {
    auto r = run_slamperf("generate " + c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_EQ(lines(r.err), 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(tmp / "x.spseq"));
}

TEST(GenerateCommand, UnwritableOutputIsAUserError) {
  auto r = run_slamperf("generate --frames 1 --size 16x12 -o /nonexistent-dir/x.spseq");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent-dir/x.spseq"), std::string::npos) << r.err;
}

TEST(GenerateCommand, HelpListsTheOptions) {
  auto r = run_slamperf("generate --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--frames", "--trajectory", "--noise", "--stereo", "--imu", "--seed", "--size", "--compression"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
}
