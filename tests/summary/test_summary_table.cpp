// The end-of-run terminal table: values, units, energy columns only when measured, failures.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "runner/summary/summary_table.h"
#include "tests/support/test_support.h"

using nlohmann::json;

namespace {

json two_algorithms(bool with_energy) {
  json ok = {{"alias", "fast"},
             {"status", "ok"},
             {"frames", {{"ok", 298}, {"lost", 2}}},
             {"frame_time_s", {{"median", 0.004}, {"p95", 0.0062}}},
             {"ate", {{"rmse", 0.0123}}},
             {"rpe", {{"trans", {{"rmse", 0.00041}}}}},
             {"memory", {{"heap_peak_bytes", 10 * 1048576}, {"rss_peak_bytes", 64 * 1048576},
                         {"gpu_peak_bytes", 0}}}};
  if (with_energy)
    ok["energy"] = {{"scope_total", {{"J_per_frame_median", 0.0215}, {"W_mean", 4.75}}},
                    {"dynamic_J", 1.5}};
  json bad = {{"alias", "broken"}, {"status", "crashed"},
              {"error", "killed by signal 11 (Segmentation fault)"}, {"frames", {{"ok", 7}, {"lost", 0}}}};
  return {{"algorithms", {ok, bad}}};
}

}  // namespace

TEST(SummaryTable, ShowsEveryColumnWithUnits) {
  std::string t = slamperf::summary::render_table(two_algorithms(true));
  for (const char* h : {"algorithm", "ok/lost", "fps", "p95 ms", "ATE cm", "RPE cm", "heap MB",
                        "RSS MB", "GPU MB", "J/frame", "W mean", "dyn J"})
    EXPECT_NE(t.find(h), std::string::npos) << h << "\n" << t;
  EXPECT_NE(t.find("298/2"), std::string::npos) << t;
  EXPECT_NE(t.find("250.0"), std::string::npos) << t;  // 1 / 4 ms
  EXPECT_NE(t.find("6.20"), std::string::npos) << t;   // p95 in ms
  EXPECT_NE(t.find("1.23"), std::string::npos) << t;   // ATE in cm
  EXPECT_NE(t.find("0.041"), std::string::npos) << t;  // RPE in cm
  EXPECT_NE(t.find("64.0"), std::string::npos) << t;   // RSS MB
  EXPECT_NE(t.find("0.0215"), std::string::npos) << t;
  EXPECT_NE(t.find("4.75"), std::string::npos) << t;
  EXPECT_EQ(t.find("\033["), std::string::npos) << "no colour unless asked";
}

TEST(SummaryTable, NoEnergyColumnsWithoutPowerData) {
  std::string t = slamperf::summary::render_table(two_algorithms(false));
  EXPECT_EQ(t.find("J/frame"), std::string::npos) << t;
  EXPECT_NE(t.find("no energy measured"), std::string::npos) << t;
}

// A scope rail vanished mid-run: no total (never half-counted), but the table names the rails
// that were measured instead of claiming that nothing was.
TEST(SummaryTable, NamesTheMeasuredRailsWhenARailVanished) {
  json summary = two_algorithms(false);
  summary["algorithms"][0]["energy"] = {
      {"rails", {{"A15", {{"J_per_frame_median", 0.0215}, {"J_total", 6.4}}},
                 {"GPU", {{"J_per_frame_median", nullptr}, {"J_total", nullptr}}}}},
      {"scope_total", {{"J_per_frame_median", nullptr}, {"W_mean", nullptr}, {"rails", {"A15", "GPU"}}}},
      {"dynamic_J", nullptr}};
  std::string t = slamperf::summary::render_table(summary);
  EXPECT_EQ(t.find("no energy measured"), std::string::npos) << t;
  EXPECT_NE(t.find("J/frame"), std::string::npos) << t;
  EXPECT_NE(t.find("fast: no energy total (a rail stopped); measured: A15 0.0215 J/frame; not measured: GPU"),
            std::string::npos)
      << t;
}

TEST(SummaryTable, FailuresInRedWithTheirError) {
  std::string t = slamperf::summary::render_table(two_algorithms(false), {.color = true});
  EXPECT_NE(t.find("\033[31mbroken"), std::string::npos) << t;
  EXPECT_NE(t.find("Segmentation fault"), std::string::npos) << t;
  EXPECT_EQ(t.find("\033[31mfast"), std::string::npos) << t;
}

TEST(SummaryTable, ControlBytesFromTheDatasetAreEscaped) {
  json s = two_algorithms(false);
  s["algorithms"][0]["sensors"] = {"cam\x1b[2J0"};
  s["algorithms"][1]["error"] = "dataset 'x\x1b]0;t\x07' is odd";
  std::string t = slamperf::summary::render_table(s);
  EXPECT_EQ(t.find("\x1b[2J"), std::string::npos) << t;  // no raw ESC
  EXPECT_EQ(t.find('\x07'), std::string::npos) << t;
  EXPECT_NE(t.find("cam\\x1b[2J0"), std::string::npos) << t;
  EXPECT_NE(t.find("x\\x1b]0;t\\x07"), std::string::npos) << t;
}

TEST(SummaryTable, AWarningMarksTheRowAndIsShownUnderIt) {
  json s = two_algorithms(false);
  s["algorithms"][0]["warnings"] = {{{"code", "most_frames_lost"}, {"message", "210 of 211 frames lost"}}};
  std::string t = slamperf::summary::render_table(s);
  EXPECT_TRUE(std::regex_search(t, std::regex("\nfast +warning +298/2 "))) << t;
  EXPECT_NE(t.find("  fast: warning: 210 of 211 frames lost\n"), std::string::npos) << t;
}

TEST(SummaryTable, TheRunsOwnFailureIsShown) {
  json s = {{"status", "failed"}, {"error", "cannot write 'out/frames.csv': No space left on device"},
            {"algorithms", json::array()}};
  std::string t = slamperf::summary::render_table(s);
  EXPECT_NE(t.find("run failed: cannot write 'out/frames.csv': No space left on device\n"), std::string::npos) << t;
}

namespace {

slamperf::test::CommandResult summary_of(const slamperf::test::TempDir& dir, const std::string& content) {
  std::ofstream(dir / "summary.json") << content;
  return slamperf::test::run_slamperf("summary '" + dir.path().string() + "'");
}

}  // namespace

TEST(SummaryTable, CommandReadsAResultDirectory) {
  slamperf::test::TempDir dir;
  json s = two_algorithms(true);
  s["algorithms"].erase(1);
  s["status"] = "ok";
  auto r = summary_of(dir, s.dump());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("fast"), std::string::npos);
  auto missing = slamperf::test::run_slamperf("summary '" + (dir / "nope").string() + "'");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("summary.json: cannot open"), std::string::npos) << missing.err;
}

TEST(SummaryTable, CommandFailsLikeTheRunItShows) {
  slamperf::test::TempDir dir;
  json s = two_algorithms(false);
  s["status"] = "failed";
  auto r = summary_of(dir, s.dump());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.out.find("broken: killed by signal 11"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("the run failed"), std::string::npos) << r.err;

  s = {{"status", "failed"}, {"error", "--power: no power rail found"}, {"algorithms", json::array()}};
  r = summary_of(dir, s.dump());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.out.find("run failed: --power: no power rail found"), std::string::npos) << r.out;

  s = {{"status", "running"}, {"algorithms", json::array()}};
  r = summary_of(dir, s.dump());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("did not finish"), std::string::npos) << r.out;
}

TEST(SummaryTable, CommandRejectsAnEmptyOrForeignSummary) {
  slamperf::test::TempDir dir;
  for (const char* content : {"{}", "[]", "{\"status\": \"ok\", \"algorithms\": []}", "{\"algorithms\": 3}"}) {
    auto r = summary_of(dir, content);
    EXPECT_EQ(r.exit_code, 1) << content;
    EXPECT_NE(r.err.find("summary.json: "), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << content;
  }
}
