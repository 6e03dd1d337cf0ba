// Energy per frame and per rail from reconstructed curves, the idle baseline, and the
// summary statistics written to summary.json (docs/power.md, outputs).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "power/attribution/energy_curve.h"

namespace slamperf::power {

struct TimeInterval {
  int64_t begin_ns = 0;
  int64_t end_ns = 0;
  double seconds() const { return static_cast<double>(end_ns - begin_ns) * 1e-9; }
};

// What the sampler recorded for one rail.
struct RailSeries {
  std::string rail;
  Reconstruction reconstruction = Reconstruction::held_backward;
  double wrap_range = 0;
  double period_s = 0;
  std::vector<Sample> samples;  // valid reads only, in time order
  // The rail stopped answering (read error / only garbage) from this time on.
  int64_t invalid_since_ns = std::numeric_limits<int64_t>::max();
  std::string invalid_reason;
};

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct FrameAttribution {
  std::vector<std::string> rails;              // in the order given
  std::vector<std::vector<double>> joules;     // [rail][frame]; NaN where the rail was invalid
  std::vector<double> scope_joules;            // [frame] sum over the scope rails; NaN if any is
  std::vector<bool> resolution_limited;        // [frame] shorter than two sensor periods
  std::vector<size_t> distinct_samples;        // [frame] new scope values inside the frame
  double sensor_period_s = 0;                  // slowest scope rail
};

// A frame is resolution-limited when it is shorter than two periods of the slowest scope
// rail. A rail's energy is only given for frames that end before it went invalid and that
// its samples reach (one period of slack for the held-backward window).
FrameAttribution attribute_frames(std::span<const RailSeries> rails,
                                  std::span<const EnergyCurve> curves,
                                  std::span<const TimeInterval> frames,
                                  std::span<const size_t> scope);

// Mean power (W) of a curve over an interval; NaN if the rail was invalid there.
double mean_power(const RailSeries& rail, const EnergyCurve& curve, TimeInterval interval);

struct EnergyStats {
  double W_mean = kNoValue;  // J_total / time inside frames
  double J_total = kNoValue;
  double J_per_frame_mean = kNoValue;
  double J_per_frame_median = kNoValue;
};

// NaN (all fields) if any frame has no value: a rail that vanished is not half-counted.
EnergyStats energy_stats(std::span<const double> joules, std::span<const TimeInterval> frames);

}  // namespace slamperf::power
