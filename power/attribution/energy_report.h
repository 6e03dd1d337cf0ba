// The "energy" block of summary.json and the per-frame energy columns of frames.csv, from
// what the sampler recorded (docs/power.md lists every key).
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "power/attribution/frame_energy.h"

namespace slamperf::power {

// Recorded series, their curves, and which of them form the declared "total".
struct EnergyInputs {
  std::vector<RailSeries> series;
  std::vector<EnergyCurve> curves;
  std::vector<size_t> scope;
};

EnergyInputs make_energy_inputs(std::vector<RailSeries> series, std::vector<size_t> scope);

// Idle power per rail (W, NaN if unavailable) over a baseline window.
std::vector<double> idle_power(const EnergyInputs& in, TimeInterval window);

// {"rails": {...}, "scope_total": {..., "rails": [...]}, "idle_W", "dynamic_J",
//  "resolution_limited", "sensor_period_s", "sampler_cpu_percent"}.
// scope_idle_W: idle power of the scope (NaN: no baseline).
nlohmann::json energy_block(const EnergyInputs& in, std::span<const TimeInterval> frames,
                            double scope_idle_W, double sampler_cpu_percent);

// Sum of the scope rails' idle power; NaN if any is NaN or the scope is empty.
double scope_idle(const EnergyInputs& in, const std::vector<double>& idle_per_rail);

// frames.csv column name of a rail: "energy_<rail>_j" with anything but [A-Za-z0-9_] -> '_'.
std::string energy_column(const std::string& rail);

// "%.9g", or "" for NaN (frames.csv: empty = not available).
std::string format_cell(double v);

// JSON number, or null for NaN.
nlohmann::json json_number(double v);

}  // namespace slamperf::power
