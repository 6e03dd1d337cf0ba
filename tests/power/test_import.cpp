// `slamperf power import`: an external meter's trace attributed to a run's frames through its
// GPIO marker edges, with the meter clock offset and drifting against the board's.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "power/gpio/frame_marker.h"
#include "power/gpio/trace_import.h"
#include "runner/common/error.h"
#include "tests/support/test_support.h"

using namespace slamperf::power;
using slamperf::test::TempDir;

namespace {

// Frames at board time 100 s + k*0.1 s lasting 0.04 s; the meter clock is 3.2 s ahead and
// runs 50 ppm fast; it samples every 0.1 ms. Power is 2 W inside frames and 0.5 W outside.
void write_run_and_trace(const TempDir& dir, int frames) {
  std::filesystem::create_directories(dir / "run");
  std::ofstream f(dir / "run/frames.csv");
  f << "algorithm,frame,timestamp_ns,begin_ns,end_ns,duration_s\n";
  for (int k = 0; k < frames; ++k) {
    const int64_t b = 100'000'000'000 + k * 100'000'000LL, e = b + 40'000'000;
    f << "alg" << (k < frames / 2 ? "A" : "B") << ',' << k << ",0," << b << ',' << e << ",0.04\n";
  }
  std::ofstream t(dir / "trace.csv");
  t << "time_s,current_A,voltage_V,gpio\n";
  auto meter = [](double board) { return 3.2 + board * (1 + 50e-6); };
  for (double board = 99.95; board < 100.0 + frames * 0.1; board += 0.0001) {
    const double phase = std::fmod(board - 100.0 + 1.0, 0.1);
    const bool in = board >= 100.0 && phase < 0.04;
    t.precision(12);
    t << meter(board) << ',' << (in ? 0.4 : 0.1) << ",5.0," << (in ? 1 : 0) << '\n';
  }
}

}  // namespace

TEST(TraceImport, AlignsByMarkerEdgesAndIntegratesEachFrame) {
  TempDir dir;
  write_run_and_trace(dir, 20);
  auto trace = read_meter_trace(dir / "trace.csv");
  auto frames = read_run_frames(dir / "run/frames.csv");
  auto r = attribute_trace(trace, frames, "trace.csv");
  EXPECT_EQ(r.edges, 40u);
  EXPECT_NEAR((r.scale - 1) * 1e6, 50, 2);
  EXPECT_LT(r.residual_rms_s, 1e-4);
  ASSERT_EQ(r.frame_joules.size(), 20u);
  for (double j : r.frame_joules) EXPECT_NEAR(j, 2.0 * 0.04, 2.0 * 0.04 * 0.01);  // within 1 %
}

TEST(TraceImport, CliWritesPerFrameEnergy) {
  TempDir dir;
  write_run_and_trace(dir, 10);
  auto res = slamperf::test::run_slamperf("power import " + (dir / "trace.csv").string() + " --run " +
                                          (dir / "run").string());
  ASSERT_EQ(res.exit_code, 0) << res.err;
  EXPECT_NE(res.out.find("aligned 20 marker edges"), std::string::npos) << res.out;
  const auto csv = slamperf::test::read_file(dir / "run/external_energy.csv");
  EXPECT_EQ(csv.rfind("algorithm,frame,begin_ns,end_ns,energy_external_j\nalgA,0,", 0), 0u) << csv;
  EXPECT_NE(slamperf::test::read_file(dir / "run/external_energy.json").find("\"algB\""), std::string::npos);
}

TEST(TraceImport, EdgeCountMismatchAndBadFilesAreClearErrors) {
  TempDir dir;
  write_run_and_trace(dir, 10);
  std::ofstream(dir / "run/frames.csv", std::ios::app) << "algB,10,0,200000000000,200040000000,0.04\n";
  auto res = slamperf::test::run_slamperf("power import " + (dir / "trace.csv").string() + " --run " +
                                          (dir / "run").string());
  EXPECT_EQ(res.exit_code, 1);
  EXPECT_NE(res.err.find("10 rising and 10 falling marker edges, but the run has 11 frames"), std::string::npos) << res.err;
  std::ofstream(dir / "bad.csv") << "time_s,power_W,gpio\n0.0,1.0,0\n0.1,abc,1\n";
  res = slamperf::test::run_slamperf("power import " + (dir / "bad.csv").string() + " --run " + (dir / "run").string());
  EXPECT_EQ(res.exit_code, 1);
  EXPECT_NE(res.err.find("bad.csv:3: not a number: 'abc'"), std::string::npos) << res.err;
  res = slamperf::test::run_slamperf("power import " + (dir / "trace.csv").string());
  EXPECT_EQ(res.exit_code, 2) << res.err;
}

TEST(GpioLine, ParsesChipAndLine) {
  auto l = parse_gpio_line("gpiochip0:17");
  EXPECT_EQ(l.chip, "gpiochip0");
  EXPECT_EQ(l.offset, 17u);
  EXPECT_EQ(parse_gpio_line("2:5").chip, "gpiochip2");
  EXPECT_THROW(parse_gpio_line("gpiochip0"), slamperf::UsageError);
  EXPECT_THROW(parse_gpio_line("gpiochip0:x"), slamperf::UsageError);
}

TEST(GpioLine, MissingChipIsAClearError) {
  try {
    open_gpio_marker({"gpiochip-does-not-exist", 3});
    FAIL();
  } catch (const slamperf::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("--gpio-marker gpiochip-does-not-exist:3"), std::string::npos) << e.what();
  }
}
