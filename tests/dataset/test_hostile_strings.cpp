// Containers carrying hostile strings or values: names and metadata that are not UTF-8 or hold
// control bytes, and ground truth with NaN or a zero quaternion.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "runner/common/error.h"
#include "runner/dataset/container.h"
#include "tests/support/test_support.h"

namespace ds = slamperf::dataset;
using slamperf::test::run_slamperf;
using ::testing::HasSubstr;

namespace {

std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// A container with one ground-truth sensor called `name` holding `poses`, and one metadata pair.
void write_gt(const std::filesystem::path& file, const std::string& name, const std::vector<ds::PoseSample>& poses,
              const std::string& metadata_value = "plain") {
  ds::ContainerWriter w(file);
  ds::SensorDesc s;
  s.type = ds::SensorType::GtTrajectory;
  s.name = name;
  const uint16_t id = w.add_sensor(s);
  for (size_t k = 0; k < poses.size(); ++k)
    w.add_frame(id, 1'000'000'000 + static_cast<int64_t>(k) * 1'000'000,
                {reinterpret_cast<const uint8_t*>(&poses[k]), sizeof(ds::PoseSample)});
  w.set_metadata("note", metadata_value);
  w.finish();
}

ds::PoseSample pose(double x, double qw = 1.0) { return ds::PoseSample{{x, 0, 0}, {0, 0, 0, qw}}; }

}  // namespace

TEST(HostileStrings, InfoJsonAndTextSurviveNamesThatAreNotUtf8) {
  slamperf::test::TempDir dir;
  write_gt(dir / "g.spseq", "gt\xff\x1b[2J", {pose(0), pose(1)}, "caf\xc3\xa9 \xfe");
  auto r = run_slamperf("info --json " + q(dir / "g.spseq"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["sensors"][0]["name"], "gt\\xff\x1b[2J");  // the invalid byte escaped, as run records it
  EXPECT_EQ(j["metadata"]["note"], "caf\xc3\xa9 \\xfe");
  r = run_slamperf("info " + q(dir / "g.spseq"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("gt\\xff\\x1b[2J (gt-trajectory"));
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos);
  r = run_slamperf("validate " + q(dir / "g.spseq"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST(HostileStrings, NewlineInTheSensorNameKeepsTheExportHeaderOneLine) {
  slamperf::test::TempDir dir;
  write_gt(dir / "g.spseq", "gt\n1.0 9 9 9 0 0 0 1", {pose(0), pose(1)});
  const auto r = run_slamperf("export-gt " + q(dir / "g.spseq") + " -o " + q(dir / "g.tum"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slamperf::test::read_file(dir / "g.tum");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 4) << text;
  EXPECT_THAT(text, HasSubstr("# ground truth 'gt\\x0a1.0 9 9 9 0 0 0 1' of "));
  EXPECT_EQ(r.out.find("\n1.0"), std::string::npos);
}

TEST(HostileStrings, NanOrZeroQuaternionGroundTruthIsNamedByExportAndValidate) {
  slamperf::test::TempDir dir;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  write_gt(dir / "nan.spseq", "groundtruth", {pose(0), pose(nan)});
  write_gt(dir / "zero.spseq", "groundtruth", {pose(0), pose(1), pose(2, 0.0)});
  for (const char* name : {"nan.spseq", "zero.spseq"}) {
    SCOPED_TRACE(name);
    auto r = run_slamperf("export-gt " + q(dir / name) + " -o " + q(dir / "t.tum"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_THAT(r.err, HasSubstr("ground-truth frame "));
    EXPECT_THAT(r.err, HasSubstr("pose not finite or quaternion not unit length"));
    EXPECT_FALSE(std::filesystem::exists(dir / "t.tum"));
    r = run_slamperf("validate " + q(dir / name));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_THAT(r.out, HasSubstr("ground-truth   FAILED"));
  }
  const auto c = ds::Container::open(dir / "zero.spseq");
  try {
    (void)c.ground_truth();
    ADD_FAILURE() << "no error";
  } catch (const slamperf::UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("frame 2 (sensor 'groundtruth', t=1002000000 ns)"));
  }
}
