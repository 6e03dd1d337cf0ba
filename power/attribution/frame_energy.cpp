#include "power/attribution/frame_energy.h"

#include <algorithm>
#include <cmath>

namespace slamperf::power {

namespace {

bool rail_covers(const RailSeries& rail, const EnergyCurve& curve, TimeInterval f) {
  if (curve.empty() || f.end_ns >= rail.invalid_since_ns) return false;
  // A held-backward value arrives up to one period after the energy it describes.
  const auto slack = static_cast<int64_t>(rail.period_s * 1e9 * 1.5) + 5'000'000;
  return curve.last_ns() + slack >= f.end_ns && curve.first_ns() - slack <= f.begin_ns;
}

}  // namespace

FrameAttribution attribute_frames(std::span<const RailSeries> rails,
                                  std::span<const EnergyCurve> curves,
                                  std::span<const TimeInterval> frames,
                                  std::span<const size_t> scope) {
  FrameAttribution out;
  out.joules.resize(rails.size());
  for (size_t r = 0; r < rails.size(); ++r) {
    out.rails.push_back(rails[r].rail);
    auto& col = out.joules[r];
    col.resize(frames.size());
    for (size_t f = 0; f < frames.size(); ++f)
      col[f] = rail_covers(rails[r], curves[r], frames[f])
                   ? curves[r].energy_between(frames[f].begin_ns, frames[f].end_ns)
                   : kNoValue;
  }
  for (size_t r : scope) out.sensor_period_s = std::max(out.sensor_period_s, rails[r].period_s);
  out.scope_joules.assign(frames.size(), 0.0);
  out.resolution_limited.resize(frames.size());
  out.distinct_samples.assign(frames.size(), 0);
  for (size_t f = 0; f < frames.size(); ++f) {
    for (size_t r : scope) {
      out.scope_joules[f] += out.joules[r][f];  // NaN propagates
      out.distinct_samples[f] += curves[r].knots_within(frames[f].begin_ns, frames[f].end_ns);
    }
    if (scope.empty()) out.scope_joules[f] = kNoValue;
    out.resolution_limited[f] = frames[f].seconds() < 2 * out.sensor_period_s;
  }
  return out;
}

double mean_power(const RailSeries& rail, const EnergyCurve& curve, TimeInterval interval) {
  if (!rail_covers(rail, curve, interval) || interval.end_ns <= interval.begin_ns) return kNoValue;
  return curve.energy_between(interval.begin_ns, interval.end_ns) / interval.seconds();
}

EnergyStats energy_stats(std::span<const double> joules, std::span<const TimeInterval> frames) {
  EnergyStats s;
  if (joules.empty()) return s;
  double total = 0, seconds = 0;
  for (size_t i = 0; i < joules.size(); ++i) {
    if (std::isnan(joules[i])) return EnergyStats{};
    total += joules[i];
    seconds += frames[i].seconds();
  }
  std::vector<double> sorted(joules.begin(), joules.end());
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  s.J_total = total;
  s.W_mean = seconds > 0 ? total / seconds : kNoValue;
  s.J_per_frame_mean = total / static_cast<double>(n);
  s.J_per_frame_median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  return s;
}

}  // namespace slamperf::power
