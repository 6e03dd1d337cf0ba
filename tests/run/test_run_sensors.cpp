// Which sensors an algorithm gets: the first declared set the dataset offers, or the ones named
// by --sensors; an algorithm the dataset cannot serve is skipped while the others run.
#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::test;

namespace {

size_t lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

bool logged(const nlohmann::json& block, const std::string& message) {
  for (const auto& entry : block["log"])
    if (entry["message"] == message) return true;
  return false;
}

}  // namespace

TEST(RunSensors, DefaultIsTheFirstDeclaredSetTheDatasetOffers) {
  TempDir out;
  auto r = run_on(stereo_sequence(), out, "-a test-sensor-echo=vo");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto block = algorithm_block(read_json(out / "summary.json"), "vo");
  EXPECT_EQ(block["sensors"], nlohmann::json({"cam0", "cam1"}));
  EXPECT_EQ(block["sensor_set"], nlohmann::json({"grey", "stereo"}));
  EXPECT_TRUE(logged(block, "init: cam0,cam1")) << block["log"];
  EXPECT_NE(r.err.find("sensors: vo cam0+cam1 (grey+stereo)"), std::string::npos) << r.err;
}

TEST(RunSensors, NamedSensorsAreTheOnesDelivered) {
  TempDir out;
  auto r = run_on(stereo_sequence(), out, "-a test-sensor-echo=vo --sensors vo=cam1 -a test-noop=n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto summary = read_json(out / "summary.json");
  auto vo = algorithm_block(summary, "vo");
  EXPECT_EQ(vo["sensors"], nlohmann::json({"cam1"}));
  EXPECT_EQ(vo["sensor_set"], nlohmann::json({"grey"}));
  EXPECT_TRUE(logged(vo, "init: cam1")) << vo["log"];
  EXPECT_EQ(vo["frames"]["processed"], 12) << vo;
  EXPECT_EQ(vo["log"].size(), 1u) << "no frame of another sensor: " << vo["log"];
  // The other algorithm keeps its own choice.
  EXPECT_EQ(algorithm_block(summary, "n")["sensors"], nlohmann::json({"rgb", "depth"}));
  auto manifest = read_json(out / "manifest.json");
  EXPECT_EQ(manifest["algorithms"][0]["sensors"], nlohmann::json({"cam1"}));
  EXPECT_NE(r.err.find("sensors: vo cam1 (grey), n rgb+depth (rgb+depth)"), std::string::npos) << r.err;
}

TEST(RunSensors, StereoCamerasComeInTheOrderGiven) {
  TempDir out;
  auto r = run_on(stereo_sequence(), out, "-a test-sensor-echo=vo --sensors vo=cam1,cam0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto vo = algorithm_block(read_json(out / "summary.json"), "vo");
  EXPECT_EQ(vo["sensors"], nlohmann::json({"cam1", "cam0"}));
  EXPECT_EQ(vo["sensor_set"], nlohmann::json({"grey", "stereo"}));
  EXPECT_TRUE(logged(vo, "init: cam1,cam0")) << vo["log"];
}

TEST(RunSensors, ASetThePluginDoesNotDeclareIsRefusedBeforeAnythingRuns) {
  TempDir out;
  auto r = run_on(stereo_sequence(), out, "-a test-noop=n --sensors n=cam0,cam1");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("--sensors n=cam0,cam1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cam0 (grey), cam1 (grey), form grey+stereo"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("declares rgb+depth | rgb | grey"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST(RunSensors, BadSensorArgumentsAreOneLineUsageErrors) {
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{"--sensors x=cam0", "--sensors x=cam0: no algorithm with alias 'x' (given: vo)"},
                        Case{"--sensors vo=cam7", "no sensor 'cam7' (it has: rgb, depth, cam0, cam1"},
                        Case{"--sensors vo=cam0 --sensors vo=cam1", "alias 'vo' already has --sensors vo=cam0"},
                        Case{"--sensors vo=cam0,cam0", "sensor 'cam0' is given twice"},
                        Case{"--sensors vo=groundtruth", "'groundtruth' is ground truth"},
                        Case{"--sensors vo", "expected <alias>=<sensor>[,<sensor>...]"},
                        Case{"--sensors vo=cam0,", "empty sensor name"},
                        Case{"--sensors vo=rgb,depth", "form rgb+depth but plugin 'test-sensor-echo' (vo) declares "
                                                       "grey+stereo | grey"}}) {
    TempDir out;
    auto r = run_on(stereo_sequence(), out, "-a test-sensor-echo=vo " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1u) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
}

TEST(RunSensors, AnAlgorithmTheDatasetCannotServeIsSkippedAndTheOthersRun) {
  TempDir out;
  auto r = run_on(rgbd_sequence(), out, "-a test-stereo-imu=s -a test-noop=n");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("s: skipped: dataset '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("needs grey+imu+stereo"), std::string::npos) << r.err;
  auto summary = read_json(out / "summary.json");
  auto s = algorithm_block(summary, "s");
  EXPECT_EQ(s["status"], "skipped");
  EXPECT_NE(s["error"].get<std::string>().find("offers rgb+depth"), std::string::npos) << s;
  EXPECT_EQ(s["sensors"], nlohmann::json::array());
  EXPECT_EQ(s["frames"]["processed"], 0);
  auto n = algorithm_block(summary, "n");
  EXPECT_EQ(n["status"], "ok");
  EXPECT_EQ(n["frames"]["processed"], 12);
  EXPECT_EQ(rows_of(read_frames(out / "frames.csv"), "n"), 12u);
}

TEST(RunSensors, NoAlgorithmTheDatasetCanServeIsAnError) {
  TempDir out;
  auto r = run_on(rgbd_sequence(), out, "-a test-stereo-imu=a -a test-stereo-imu=b");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("no algorithm can run on this dataset"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(a) needs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(b) needs"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}
