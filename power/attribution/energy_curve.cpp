#include "power/attribution/energy_curve.h"

#include <algorithm>

namespace slamperf::power {

namespace {

// Keeps the first sample of every run of equal values, timed midway between the previous
// run's last read and this run's first read (no earlier than half a period before the read).
std::vector<Sample> distinct_values(std::span<const Sample> samples, int64_t period_ns) {
  std::vector<Sample> out;
  out.reserve(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    if (i == 0) {
      out.push_back(samples[0]);
    } else if (samples[i].value != samples[i - 1].value) {
      int64_t at = samples[i - 1].t_ns + (samples[i].t_ns - samples[i - 1].t_ns) / 2;
      if (period_ns > 0) at = std::max(at, samples[i].t_ns - period_ns / 2);
      out.push_back({at, samples[i].value});
    }
  }
  return out;
}

// A held-backward value describes only its own conversion window: before that window the
// previous value still held, so add a knot carrying it to the window's start.
std::vector<Sample> limit_to_windows(const std::vector<Sample>& knots, int64_t period_ns) {
  std::vector<Sample> out;
  out.reserve(knots.size() * 2);
  for (size_t i = 0; i < knots.size(); ++i) {
    if (i > 0 && knots[i].t_ns - period_ns > out.back().t_ns)
      out.push_back({knots[i].t_ns - period_ns, knots[i - 1].value});
    out.push_back(knots[i]);
  }
  return out;
}

}  // namespace

EnergyCurve EnergyCurve::build(std::span<const Sample> samples, Reconstruction reconstruction,
                               double period_s, double wrap_range, bool collapse_repeats) {
  EnergyCurve c;
  const auto period_ns = static_cast<int64_t>(period_s * 1e9);
  // Near-instantaneous readings (trapezoid) are placed at their own read time; only cached
  // values (averaging sensors, counters) are re-timed to when they changed.
  auto knots = collapse_repeats && reconstruction != Reconstruction::trapezoid
                   ? distinct_values(samples, period_ns)
                   : std::vector<Sample>(samples.begin(), samples.end());
  if (reconstruction == Reconstruction::held_backward && period_ns > 0) knots = limit_to_windows(knots, period_ns);
  if (knots.empty()) return c;
  // Reads after the last change still confirm that value: keep the last read as a knot so
  // the curve spans the whole sampled interval (a constant rail has one distinct value).
  if (samples.back().t_ns > knots.back().t_ns) knots.push_back({samples.back().t_ns, knots.back().value});
  const size_t n = knots.size();
  c.t_.resize(n);
  c.e_.resize(n);
  c.p0_.assign(n, 0);
  c.p1_.assign(n, 0);
  c.t_[0] = knots[0].t_ns;
  c.e_[0] = 0;
  for (size_t i = 1; i < n; ++i) {
    c.t_[i] = knots[i].t_ns;
    const double dt = static_cast<double>(knots[i].t_ns - knots[i - 1].t_ns) * 1e-9;
    double de = 0;
    switch (reconstruction) {
      case Reconstruction::held_backward:
        c.p0_[i] = c.p1_[i] = knots[i].value;
        de = knots[i].value * dt;
        break;
      case Reconstruction::trapezoid:
        c.p0_[i] = knots[i - 1].value;
        c.p1_[i] = knots[i].value;
        de = 0.5 * (knots[i - 1].value + knots[i].value) * dt;
        break;
      case Reconstruction::counter: {
        de = knots[i].value - knots[i - 1].value;
        if (de < 0) de += wrap_range;  // one wrap per interval at most (sampled often enough)
        if (de < 0) de = 0;            // a reset without a known range: no energy to claim
        c.p0_[i] = c.p1_[i] = dt > 0 ? de / dt : 0;
        break;
      }
    }
    c.e_[i] = c.e_[i - 1] + de;
  }
  if (reconstruction == Reconstruction::counter) {
    c.p_before_ = n > 1 ? c.p0_[1] : 0;
    c.p_after_ = n > 1 ? c.p1_[n - 1] : 0;
  } else {
    c.p_before_ = knots.front().value;
    c.p_after_ = knots.back().value;
  }
  return c;
}

double EnergyCurve::energy_at(int64_t t_ns) const {
  if (t_.empty()) return 0;
  if (t_ns <= t_.front()) return e_.front() - p_before_ * static_cast<double>(t_.front() - t_ns) * 1e-9;
  if (t_ns >= t_.back()) return e_.back() + p_after_ * static_cast<double>(t_ns - t_.back()) * 1e-9;
  // First knot strictly after t: the interval (t[i-1], t[i]] contains t.
  const size_t i = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t_ns) - t_.begin());
  const double tau = static_cast<double>(t_ns - t_[i - 1]) * 1e-9;
  const double span = static_cast<double>(t_[i] - t_[i - 1]) * 1e-9;
  const double slope = span > 0 ? (p1_[i] - p0_[i]) / span : 0;
  return e_[i - 1] + p0_[i] * tau + 0.5 * slope * tau * tau;
}

size_t EnergyCurve::knots_within(int64_t a_ns, int64_t b_ns) const {
  auto lo = std::lower_bound(t_.begin(), t_.end(), a_ns);
  auto hi = std::upper_bound(t_.begin(), t_.end(), b_ns);
  return hi > lo ? static_cast<size_t>(hi - lo) : 0;
}

}  // namespace slamperf::power
