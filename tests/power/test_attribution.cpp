// Energy per frame against analytic waveforms: constant, steps aligned and misaligned with
// frames and sensor windows, ramps; counters with wrap-around; vanished rails.
#include <gtest/gtest.h>

#include <cmath>

#include "power/attribution/energy_report.h"
#include "power/attribution/frame_energy.h"
#include "tests/power/power_fixtures.h"

using namespace slamperf::power;
using slamperf::test::averaging_sensor;
using slamperf::test::ns;

namespace {

constexpr double kTol = 1e-9;

TimeInterval frame(double a, double b) { return {ns(a), ns(b)}; }

}  // namespace

TEST(EnergyCurve, ConstantPowerIsExactForAnyFrame) {
  auto E = [](double t) { return 2.5 * t; };
  auto s = averaging_sensor(E, 0.1, 0.001, 2.0);
  auto c = EnergyCurve::build(s, Reconstruction::held_backward, 0.1);
  EXPECT_NEAR(c.energy_between(ns(0.3037), ns(0.3372)), 2.5 * 0.0335, kTol);
  EXPECT_NEAR(c.energy_between(ns(1.0), ns(1.9)), 2.5 * 0.9, kTol);
}

TEST(EnergyCurve, StepOnWindowBoundaryIsExactForFramesAcrossIt) {
  // 1 W before 0.5 s, 3 W after; windows of 0.1 s, so the step is on a window edge.
  auto E = [](double t) { return t < 0.5 ? t : 0.5 + 3 * (t - 0.5); };
  auto s = averaging_sensor(E, 0.1, 0.001, 2.0);
  auto c = EnergyCurve::build(s, Reconstruction::held_backward, 0.1);
  EXPECT_NEAR(c.energy_between(ns(0.43), ns(0.61)), 0.07 * 1 + 0.11 * 3, kTol);
  EXPECT_NEAR(c.energy_between(ns(0.2), ns(0.45)), 0.25, kTol);
  EXPECT_NEAR(c.energy_between(ns(0.52), ns(0.97)), 0.45 * 3, kTol);
}

TEST(EnergyCurve, AValueCoversOnlyItsOwnWindowNotTheWholeRunOfRepeats) {
  // 1 W for a long time, then 3 W: the first 3 W value says nothing about the earlier windows.
  auto E = [](double t) { return t < 1.5 ? t : 1.5 + 3 * (t - 1.5); };
  auto s = averaging_sensor(E, 0.1, 0.001, 2.0);
  auto c = EnergyCurve::build(s, Reconstruction::held_backward, 0.1);
  EXPECT_NEAR(c.energy_between(ns(0.2), ns(1.4)), 1.2, kTol);
  EXPECT_NEAR(c.energy_between(ns(1.4), ns(1.6)), 0.1 + 0.3, kTol);
}

TEST(EnergyCurve, StepInsideAWindowIsExactOverWindowAlignedSpans) {
  // Step at 0.55 s, inside the window [0.5, 0.6]: only its mean (2 W) is observable.
  auto E = [](double t) { return t < 0.55 ? t : 0.55 + 3 * (t - 0.55); };
  auto s = averaging_sensor(E, 0.1, 0.001, 2.0);
  auto c = EnergyCurve::build(s, Reconstruction::held_backward, 0.1);
  EXPECT_NEAR(c.energy_between(ns(0.5), ns(0.6)), E(0.6) - E(0.5), kTol);
  EXPECT_NEAR(c.energy_between(ns(0.3), ns(1.3)), E(1.3) - E(0.3), kTol);
  // A frame misaligned with both: within |dP| x window of the truth, and equal to the
  // reconstruction (2 W over [0.5, 0.6]).
  EXPECT_NEAR(c.energy_between(ns(0.52), ns(0.57)), 0.05 * 2, kTol);
  // Frames tiling [0.3, 1.3] at arbitrary boundaries sum to the exact total.
  const std::vector<double> cuts = {0.3, 0.337, 0.5123, 0.55, 0.5871, 0.9, 1.0001, 1.3};
  double sum = 0;
  for (size_t i = 1; i < cuts.size(); ++i) sum += c.energy_between(ns(cuts[i - 1]), ns(cuts[i]));
  EXPECT_NEAR(sum, E(1.3) - E(0.3), kTol);
}

TEST(EnergyCurve, RampWithAveragingSensorIsExactOnWindowAlignedFrames) {
  auto E = [](double t) { return t + t * t; };  // P = 1 + 2t
  auto s = averaging_sensor(E, 0.05, 0.001, 2.0);
  auto c = EnergyCurve::build(s, Reconstruction::held_backward, 0.05);
  EXPECT_NEAR(c.energy_between(ns(0.2), ns(0.45)), E(0.45) - E(0.2), kTol);
  EXPECT_NEAR(c.energy_between(ns(1.0), ns(1.05)), E(1.05) - E(1.0), kTol);
}

TEST(EnergyCurve, RampWithInstantaneousSamplesIsExactForAnyFrame) {
  std::vector<Sample> s;
  for (int i = 0; i <= 2000; ++i) s.push_back({ns(i * 0.001), 1 + 2 * (i * 0.001)});
  auto c = EnergyCurve::build(s, Reconstruction::trapezoid);
  auto E = [](double t) { return t + t * t; };
  EXPECT_NEAR(c.energy_between(ns(0.30371), ns(0.33729)), E(0.33729) - E(0.30371), 1e-8);
  EXPECT_NEAR(c.energy_between(ns(0.0005), ns(1.9995)), E(1.9995) - E(0.0005), 1e-8);
}

TEST(EnergyCurve, CounterIsDifferencedAcrossAWrap) {
  // 7 W into a counter that wraps at 100 J, starting at 95 J: it wraps at t = 5/7 s.
  std::vector<Sample> s;
  for (int i = 0; i <= 200; ++i) {
    const double t = i * 0.01;
    s.push_back({ns(t), std::fmod(95 + 7 * t, 100.0)});
  }
  auto c = EnergyCurve::build(s, Reconstruction::counter, 0.001, 100.0);
  EXPECT_NEAR(c.energy_between(ns(0.6), ns(0.8)), 7 * 0.2, 1e-9);  // across the wrap
  EXPECT_NEAR(c.energy_between(ns(0.1), ns(1.9)), 7 * 1.8, 1e-9);
  // Without the range the wrap cannot be undone: that interval loses its energy, never goes negative.
  auto no_range = EnergyCurve::build(s, Reconstruction::counter, 0.001, 0.0);
  EXPECT_GE(no_range.energy_between(ns(0.6), ns(0.8)), 0.0);
  EXPECT_LT(no_range.energy_between(ns(0.6), ns(0.8)), 7 * 0.2);
}

TEST(FrameAttribution, FlagsFramesShorterThanTwoSensorPeriods) {
  RailSeries r;
  r.rail = "A15";
  r.period_s = 0.263808;
  r.samples = averaging_sensor([](double t) { return 2.0 * t; }, r.period_s, 0.01, 5.0);
  std::vector<RailSeries> rails{r};
  std::vector<EnergyCurve> curves{EnergyCurve::build(r.samples, r.reconstruction, r.period_s)};
  std::vector<TimeInterval> frames{frame(1.0, 1.033), frame(2.0, 2.6)};
  std::vector<size_t> scope{0};
  auto a = attribute_frames(rails, curves, frames, scope);
  EXPECT_TRUE(a.resolution_limited[0]);
  EXPECT_FALSE(a.resolution_limited[1]);
  EXPECT_NEAR(a.joules[0][0], 2.0 * 0.033, kTol);
  EXPECT_NEAR(a.scope_joules[1], 2.0 * 0.6, kTol);
  EXPECT_DOUBLE_EQ(a.sensor_period_s, 0.263808);
}

TEST(FrameAttribution, RailThatVanishedHasNoValueAfterwardsAndOthersContinue) {
  RailSeries good, gone;
  good.rail = "A15";
  gone.rail = "GPU";
  good.period_s = gone.period_s = 0.01;
  good.samples = averaging_sensor([](double t) { return 1.0 * t; }, 0.01, 0.001, 3.0);
  gone.samples = averaging_sensor([](double t) { return 0.5 * t; }, 0.01, 0.001, 1.0);
  gone.invalid_since_ns = ns(1.0);
  std::vector<RailSeries> rails{good, gone};
  std::vector<EnergyCurve> curves{EnergyCurve::build(good.samples, good.reconstruction, 0.01),
                                  EnergyCurve::build(gone.samples, gone.reconstruction, 0.01)};
  std::vector<TimeInterval> frames{frame(0.5, 0.6), frame(2.0, 2.1)};
  std::vector<size_t> scope{0, 1};
  auto a = attribute_frames(rails, curves, frames, scope);
  EXPECT_NEAR(a.joules[1][0], 0.05, kTol);
  EXPECT_TRUE(std::isnan(a.joules[1][1]));
  EXPECT_NEAR(a.joules[0][1], 0.1, kTol);
  EXPECT_TRUE(std::isnan(a.scope_joules[1]));  // a total without one of its rails is not a total
  auto stats = energy_stats(a.joules[1], frames);
  EXPECT_TRUE(std::isnan(stats.J_total));
  auto ok = energy_stats(a.joules[0], frames);
  EXPECT_NEAR(ok.J_total, 0.2, kTol);
  EXPECT_NEAR(ok.W_mean, 1.0, kTol);
}

TEST(EnergyStats, MedianIsTheMeanOfTheMiddlePair) {
  std::vector<double> j{1, 4, 2, 3};
  std::vector<TimeInterval> f(4, frame(0, 0.5));
  auto s = energy_stats(j, f);
  EXPECT_DOUBLE_EQ(s.J_total, 10);
  EXPECT_DOUBLE_EQ(s.J_per_frame_mean, 2.5);
  EXPECT_DOUBLE_EQ(s.J_per_frame_median, 2.5);
  EXPECT_DOUBLE_EQ(s.W_mean, 5.0);
}

TEST(EnergyReport, BlockHasExactlyTheDocumentedKeys) {
  RailSeries a, b;
  a.rail = "VDD_IN";
  b.rail = "VDD_SOC";
  a.period_s = b.period_s = 0.01;
  a.samples = averaging_sensor([](double t) { return 4.0 * t; }, 0.01, 0.001, 3.0);
  b.samples = averaging_sensor([](double t) { return 1.0 * t; }, 0.01, 0.001, 3.0);
  auto in = make_energy_inputs({a, b}, {0});
  std::vector<TimeInterval> frames{frame(1.0, 1.5), frame(1.5, 2.0)};
  const double idle = scope_idle(in, idle_power(in, frame(0.1, 0.9)));
  EXPECT_NEAR(idle, 4.0, 1e-9);
  auto j = energy_block(in, frames, idle, 0.5);
  std::vector<std::string> keys;
  for (auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"dynamic_J", "idle_W", "rails", "resolution_limited",
                                            "sampler_cpu_percent", "scope_total", "sensor_period_s"}));
  EXPECT_NEAR(j["rails"]["VDD_IN"]["J_total"].get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(j["rails"]["VDD_SOC"]["J_per_frame_median"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(j["scope_total"]["rails"], nlohmann::json::array({"VDD_IN"}));  // the parent alone
  EXPECT_NEAR(j["scope_total"]["W_mean"].get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(j["dynamic_J"].get<double>(), 0.0, 1e-9);
  EXPECT_FALSE(j["resolution_limited"].get<bool>());
  EXPECT_EQ(energy_column("package-0/core"), "energy_package_0_core_j");
  EXPECT_EQ(format_cell(kNoValue), "");
}
