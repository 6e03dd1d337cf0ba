// `slamperf run` facing hostile inputs: bytes that are not UTF-8 in the dataset path and in a
// -p value (the run goes on, result files hold the byte escaped as \xNN), and ground truth that is NaN.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "runner/dataset/container.h"

#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::test;

TEST(RunHostile, PathAndParameterBytesThatAreNotUtf8AreRecordedNotFatal) {
  TempDir tmp;
  const fs::path input = tmp / "seq\xff.spseq";
  fs::copy_file(rgbd_sequence(), input);
  const auto r = run_slamperf("run -i '" + input.string() + "' -o '" + (tmp / "out").string() +
                              "' -a test-params=p -p 'p.tags=x\xfe,y'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "out/manifest.json.tmp"));
  const auto manifest = read_json(tmp / "out/manifest.json");
  EXPECT_NE(manifest["dataset"]["path"].get<std::string>().find("seq\\xff.spseq"), std::string::npos);
  EXPECT_EQ(manifest["algorithms"][0]["parameters"]["tags"][0], "x\\xfe");
  const auto summary = read_json(tmp / "out/summary.json");
  EXPECT_EQ(summary["status"], "ok");
}

TEST(RunHostile, NanGroundTruthIsRefusedNamingTheFrameBeforeAnythingIsWritten) {
  namespace ds = slamperf::dataset;
  TempDir tmp;
  // The test sequence again, with its third ground-truth pose made NaN.
  {
    const ds::Container in = ds::Container::open(rgbd_sequence());
    ds::ContainerWriter out(tmp / "nan.spseq");
    for (const ds::SensorDesc& s : in.sensors()) out.add_sensor(s);
    std::vector<uint8_t> scratch;
    int gt_seen = 0;
    for (size_t i = 0; i < in.frame_count(); ++i) {
      const auto payload = in.read(i, scratch);
      std::vector<uint8_t> bytes(payload.begin(), payload.end());
      if (in.sensors()[in.frame(i).sensor_id].type == ds::SensorType::GtTrajectory && gt_seen++ == 2) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        std::memcpy(bytes.data(), &nan, sizeof nan);  // t.x
      }
      out.add_frame(in.frame(i).sensor_id, in.frame(i).timestamp_ns, bytes);
    }
    out.finish();
  }
  const auto r = run_slamperf("run -i '" + (tmp / "nan.spseq").string() + "' -o '" + (tmp / "out").string() +
                              "' -a test-noop");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("pose not finite or quaternion not unit length"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ground-truth frame "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "out/summary.json"));
}
