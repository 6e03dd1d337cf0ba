// Command-line handling of `slamperf run`: parameter validation before anything runs,
// duplicates, order independence, --start/--frames, --realtime.
#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::test;

namespace {

CommandResult run_in(const TempDir& out, const std::string& args) {
  return run_slamperf("run -i '" + rgbd_sequence().string() + "' -o '" + out.path().string() + "' " + args);
}

// Runs with a bad command line: exit 2, one line naming the problem, nothing written.
void expect_usage_error(const std::string& args, const std::string& message) {
  TempDir out;
  auto r = run_in(out, args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out / "frames.csv")) << args;
}

}  // namespace

TEST(RunOptions, BadParametersAreRejectedBeforeAnythingRuns) {
  expect_usage_error("-a test-params=p -p p.nope=1", "-p p.nope=1: unknown parameter 'nope'");
  expect_usage_error("-a test-params=p -p p.count=abc", "'abc' is not an integer");
  expect_usage_error("-a test-params=p -p p.count=11", "outside the range [1, 10]");
  expect_usage_error("-a test-params=p -p p.level=3", "not one of 1|2|4|8");
  expect_usage_error("-a test-params=p -p p.method=slow", "not one of fast|accurate");
  expect_usage_error("-a test-params=p -p p.flag=maybe", "not a boolean");
  expect_usage_error("-a test-params=p -p p.pyramid=1,2", "2 element(s), 3 expected");
  expect_usage_error("-a test-params=p -p p.count=2 -p p.count=3", "parameter given twice");
  expect_usage_error("-a test-params=p -p q.count=2", "no algorithm with alias 'q'");
  expect_usage_error("-a test-params=p -p count=2", "expected <alias>.<parameter>=<value>");
}

TEST(RunOptions, DuplicatesAndConflictsAreErrors) {
  expect_usage_error("-a test-noop --frames 3 --frames 4", "option '--frames' given more than once");
  expect_usage_error("-a test-noop -a test-noop", "alias 'test-noop' is used twice");
  expect_usage_error("-a test-noop --frames 0", "--frames must be >= 1");
  expect_usage_error("-a test-noop --no-such-option", "unknown option '--no-such-option'");
  expect_usage_error("-a test-noop --realtime --realtime", "option '--realtime' given more than once");
}

TEST(RunOptions, FrameTimeoutMustBeAFiniteNumberOfSeconds) {
  // nan and inf would otherwise switch the watchdog off without a word.
  for (const char* bad : {"nan", "inf", "-inf", "-1", "1e30"})
    expect_usage_error(std::string("-a test-noop --frame-timeout=") + bad,
                       "--frame-timeout must be a number of seconds from 0 (never) to 31536000 (got ");
}

TEST(RunOptions, ParameterValuesReachThePluginAndTheManifest) {
  TempDir out;
  auto r = run_in(out, "-a test-params=p -p p.flag=true -p p.count=7 -p p.ratio=0.25 -p p.method=accurate "
                       "-p p.volume=2 -p p.pyramid=3,2,1 --frames 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto p = algorithm_block(read_json(out / "summary.json"), "p");
  ASSERT_FALSE(p["log"].empty());
  EXPECT_EQ(p["log"][0]["message"],
            "flag=1 count=7 level=2 ratio=0.25 scale=1.5 method=accurate label=none pyramid=3,2,1 volume=2,2,2");
  auto params = read_json(out / "manifest.json")["algorithms"][0]["parameters"];
  EXPECT_EQ(params["flag"], true);
  EXPECT_EQ(params["count"], 7);
  EXPECT_EQ(params["level"], 2);
  EXPECT_EQ(params["method"], "accurate");
  EXPECT_EQ(params["volume"], (std::vector<double>{2, 2, 2}));
  EXPECT_EQ(params["tags"], (std::vector<std::string>{"a", "b"}));
}

TEST(RunOptions, OptionOrderDoesNotMatter) {
  TempDir a, b;
  auto r1 = run_in(a, "-a test-params=p -p p.count=3 --frames 3 -a test-noop -p p.method=accurate");
  auto r2 = run_slamperf("run -p p.method=accurate --frames 3 -o '" + b.path().string() + "' -a test-noop -p p.count=3 -i '" +
                         rgbd_sequence().string() + "' -a test-params=p");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  auto m1 = read_json(a / "manifest.json"), m2 = read_json(b / "manifest.json");
  auto params_of = [](const nlohmann::json& m, const std::string& alias) {
    for (const auto& x : m["algorithms"])
      if (x["alias"] == alias) return x["parameters"];
    return nlohmann::json(nullptr);
  };
  EXPECT_EQ(params_of(m1, "p"), params_of(m2, "p"));
  EXPECT_EQ(params_of(m1, "p")["count"], 3);
  EXPECT_EQ(rows_of(read_frames(a / "frames.csv"), "p"), 3u);
  EXPECT_EQ(rows_of(read_frames(b / "frames.csv"), "p"), 3u);
}

TEST(RunOptions, StartAndFramesSelectTheWindow) {
  TempDir out;
  auto r = run_in(out, "-a test-noop --start 2 --frames 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto frames = read_frames(out / "frames.csv");
  ASSERT_EQ(frames.rows.size(), 5u);
  EXPECT_EQ(frames.rows.front()[1], "2");
  EXPECT_EQ(frames.rows.back()[1], "6");
  EXPECT_NEAR(std::stoll(frames.rows.front()[2]), 66666667, 1);  // frame 2 at 30 Hz

  TempDir past;
  auto bad = run_in(past, "-a test-noop --start 12");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--start 12 is past the last frame"), std::string::npos) << bad.err;
}

TEST(RunOptions, RealtimeFollowsTheDatasetClock) {
  TempDir out;
  auto r = run_in(out, "-a test-noop --realtime --frames 6");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto frames = read_frames(out / "frames.csv");
  ASSERT_EQ(frames.rows.size(), 6u);
  // Frames are released at the dataset's 30 Hz: begin times follow the timestamps (a free
  // run of the no-op plugin takes well under 1 ms for all six). The schedule is anchored
  // before the first frame, so that frame may start late by the loop's start-up, under load a
  // few ms: hence the 20 ms slack on the 167 ms span.
  int64_t wall = std::stoll(frames.rows.back()[3]) - std::stoll(frames.rows.front()[3]);
  int64_t data = std::stoll(frames.rows.back()[2]) - std::stoll(frames.rows.front()[2]);
  EXPECT_GE(wall, data - 20000000);
  EXPECT_LT(wall, data + 100000000);
  EXPECT_EQ(read_json(out / "manifest.json")["options"]["realtime"], true);
}

TEST(RunOptions, ProgressLineOnlyOnATerminalUnlessAskedFor) {
  TempDir out1, out2;
  auto quiet = run_in(out1, "-a test-noop");  // stderr is a pipe here
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("frame 12/12"), std::string::npos) << quiet.err;
  auto shown = run_in(out2, "-a test-noop --progress");  // what `slamperf remote` asks the board for
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.err.find("frame 12/12"), std::string::npos) << shown.err;
}
