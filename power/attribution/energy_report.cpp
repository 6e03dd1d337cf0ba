#include "power/attribution/energy_report.h"

#include <cmath>
#include <cstdio>

namespace slamperf::power {

EnergyInputs make_energy_inputs(std::vector<RailSeries> series, std::vector<size_t> scope) {
  EnergyInputs in;
  in.series = std::move(series);
  in.scope = std::move(scope);
  for (const auto& s : in.series) in.curves.push_back(EnergyCurve::build(s.samples, s.reconstruction, s.period_s, s.wrap_range));
  return in;
}

std::vector<double> idle_power(const EnergyInputs& in, TimeInterval window) {
  std::vector<double> out;
  for (size_t r = 0; r < in.series.size(); ++r) out.push_back(mean_power(in.series[r], in.curves[r], window));
  return out;
}

double scope_idle(const EnergyInputs& in, const std::vector<double>& idle_per_rail) {
  if (in.scope.empty()) return kNoValue;
  double sum = 0;
  for (size_t r : in.scope) sum += idle_per_rail[r];  // NaN propagates
  return sum;
}

nlohmann::json json_number(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

std::string format_cell(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string energy_column(const std::string& rail) {
  std::string name = "energy_";
  for (char c : rail) name += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  return name + "_j";
}

namespace {

nlohmann::json stats_json(const EnergyStats& s) {
  return {{"W_mean", json_number(s.W_mean)},
          {"J_total", json_number(s.J_total)},
          {"J_per_frame_mean", json_number(s.J_per_frame_mean)},
          {"J_per_frame_median", json_number(s.J_per_frame_median)}};
}

}  // namespace

nlohmann::json energy_block(const EnergyInputs& in, std::span<const TimeInterval> frames,
                            double scope_idle_W, double sampler_cpu_percent) {
  const auto a = attribute_frames(in.series, in.curves, frames, in.scope);
  nlohmann::json block;
  block["rails"] = nlohmann::json::object();
  for (size_t r = 0; r < in.series.size(); ++r)
    block["rails"][in.series[r].rail] = stats_json(energy_stats(a.joules[r], frames));
  const EnergyStats total = energy_stats(a.scope_joules, frames);
  nlohmann::json scope = stats_json(total);
  scope["rails"] = nlohmann::json::array();
  for (size_t r : in.scope) scope["rails"].push_back(in.series[r].rail);
  block["scope_total"] = scope;
  double active_s = 0;
  for (const auto& f : frames) active_s += f.seconds();
  block["idle_W"] = json_number(scope_idle_W);
  block["dynamic_J"] = json_number(total.J_total - scope_idle_W * active_s);
  bool limited = false;
  for (bool b : a.resolution_limited) limited = limited || b;
  block["resolution_limited"] = limited;
  block["sensor_period_s"] = a.sensor_period_s;
  block["sampler_cpu_percent"] = sampler_cpu_percent;
  return block;
}

}  // namespace slamperf::power
