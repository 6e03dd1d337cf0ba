// Cumulative energy E(t) of one rail, reconstructed from its samples (docs/power.md, energy
// per frame). The energy of any interval [a, b] is E(b) - E(a), with partial sensor windows
// pro-rated, so frames need not line up with sensor refreshes.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "power/sensor/rail_sensor.h"

namespace slamperf::power {

// One read of one rail: when (CLOCK_MONOTONIC ns, midpoint of the read) and the value in W
// (power rails) or J (counters, before unwrapping).
struct Sample {
  int64_t t_ns = 0;
  double value = 0;
};

class EnergyCurve {
 public:
  EnergyCurve() = default;
  // Repeated values (reads faster than the sensor refresh) are collapsed: a new value is
  // placed midway between the last read that still showed the old one and the first that
  // showed the new one, but no earlier than half a period before its read. A held-backward
  // value covers at most one period (its conversion window) before that time; the previous
  // value holds until then. Counters are unwrapped with wrap_range (J; 0 = never wraps).
  // Trapezoid readings are taken as instantaneous at their read time and never collapsed;
  // collapse_repeats=false keeps every sample of the other kinds too.
  static EnergyCurve build(std::span<const Sample> samples, Reconstruction reconstruction,
                           double period_s = 0, double wrap_range = 0, bool collapse_repeats = true);

  bool empty() const { return t_.empty(); }
  size_t knots() const { return t_.size(); }
  int64_t first_ns() const { return t_.empty() ? 0 : t_.front(); }
  int64_t last_ns() const { return t_.empty() ? 0 : t_.back(); }
  // Energy in J since the first knot; power is held constant before the first and after
  // the last knot.
  double energy_at(int64_t t_ns) const;
  double energy_between(int64_t a_ns, int64_t b_ns) const { return energy_at(b_ns) - energy_at(a_ns); }
  // Distinct values whose timestamps fall inside [a, b].
  size_t knots_within(int64_t a_ns, int64_t b_ns) const;

 private:
  std::vector<int64_t> t_;   // knot times
  std::vector<double> e_;    // E at each knot
  std::vector<double> p0_;   // power at the start of the interval ending at knot i (i >= 1)
  std::vector<double> p1_;   // power at its end
  double p_before_ = 0;
  double p_after_ = 0;
};

}  // namespace slamperf::power
