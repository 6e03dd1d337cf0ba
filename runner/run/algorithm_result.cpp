#include "runner/run/algorithm_result.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "runner/run/plugin_library.h"

namespace slamperf::run {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  double pos = p / 100.0 * static_cast<double>(v.size() - 1);
  size_t lo = static_cast<size_t>(std::floor(pos));
  size_t hi = std::min(lo + 1, v.size() - 1);
  double frac = pos - static_cast<double>(lo);
  return v[lo] + (v[hi] - v[lo]) * frac;
}

void AlgorithmResult::add_frame(const FrameRecordWire& r, const int64_t* phase_ns) {
  durations_s.push_back(static_cast<double>(r.end_ns - r.begin_ns) / 1e9);
  cpu_s.push_back(static_cast<double>(r.cpu_ns) / 1e9);
  phase_total_s.resize(phases.size(), 0);
  phase_frames.resize(phases.size(), 0);
  for (size_t p = 0; p < phases.size() && p < r.phase_count; ++p) {
    phase_total_s[p] += static_cast<double>(phase_ns[p]) / 1e9;
    phase_frames[p] += phase_ns[p] > 0 ? 1 : 0;
  }
  switch (static_cast<FrameStatus>(r.status)) {
    case FrameStatus::Ok: ++count_ok; break;
    case FrameStatus::Lost: ++count_lost; break;
    case FrameStatus::Initialising: ++count_initialising; break;
    case FrameStatus::Failed: ++count_failed; break;
  }
  heap_peak = std::max(heap_peak, r.heap_peak_bytes);
  rss_peak = std::max(rss_peak, r.rss_bytes);
  gpu_peak = std::max(gpu_peak, r.gpu_bytes);
  intervals.push_back({r.frame, r.begin_ns, r.end_ns});
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = r.T_world_body[i];
  Eigen::Isometry3d pose;
  pose.matrix() = m;
  trajectory.push_back(r.timestamp_ns, pose);
}

void AlgorithmResult::mark_concurrent(size_t p) {
  phase_total_s.resize(phases.size(), 0);
  phase_frames.resize(phases.size(), 0);
  phase_concurrent.resize(phases.size(), false);
  phase_concurrent_s.resize(phases.size(), 0);
  if (p < phases.size()) phase_concurrent[p] = true;
}

void AlgorithmResult::add_concurrent(const ConcurrentPhaseWire& w) {
  if (w.phase < 0 || static_cast<size_t>(w.phase) >= phases.size()) return;
  const auto p = static_cast<size_t>(w.phase);
  mark_concurrent(p);
  phase_total_s[p] += static_cast<double>(w.ns) / 1e9;
  phase_concurrent_s[p] += static_cast<double>(w.ns) / 1e9;
}

nlohmann::json result_warnings(const AlgorithmResult& r) {
  nlohmann::json warnings = nlohmann::json::array();
  const auto processed = static_cast<int64_t>(r.durations_s.size());
  // Tracking lost for most of the window: the run "completed", but its speed is that of an
  // algorithm that gave up, and its accuracy rests on a handful of poses.
  if (processed > 0 && 2 * r.count_lost > processed)
    warnings.push_back({{"code", "most_frames_lost"},
                        {"message", std::to_string(r.count_lost) + " of " + std::to_string(processed) +
                                        " frames lost: fps and accuracy describe lost tracking"}});
  // Work the plugin's own threads never ended is missing from its phases' totals.
  if (r.concurrent_unfinished.value_or(0) > 0)
    warnings.push_back({{"code", "concurrent_unfinished"},
                        {"message", std::to_string(*r.concurrent_unfinished) +
                                        " piece(s) of concurrent phase work never ended: phase totals lack them"}});
  return warnings;
}

nlohmann::json summary_block(const AlgorithmSpec& spec, const AlgorithmResult& r) {
  auto opt = [](int64_t v) { return v >= 0 ? nlohmann::json(v) : nlohmann::json(nullptr); };
  const auto& d = r.durations_s;
  double total = std::accumulate(d.begin(), d.end(), 0.0);
  double cpu_total = std::accumulate(r.cpu_s.begin(), r.cpu_s.end(), 0.0);
  nlohmann::json j;
  j["alias"] = spec.alias;
  j["plugin"] = spec.library->name();
  j["plugin_path"] = spec.library->path().string();
  j["status"] = r.status;
  j["error"] = r.error ? nlohmann::json(*r.error) : nlohmann::json(nullptr);
  j["failure_frame"] = r.failure_frame ? nlohmann::json(*r.failure_frame) : nlohmann::json(nullptr);
  j["sensor_set"] = sensor_set_names(spec.sensors.set);
  j["sensors"] = sensor_names(spec.sensors);
  j["frames"] = {{"processed", d.size()},     {"ok", r.count_ok},
                 {"lost", r.count_lost},      {"initialising", r.count_initialising},
                 {"failed", r.count_failed},  {"skipped", r.skipped},
                 {"in_window", spec.schedule.primary_in_window}};
  j["warnings"] = result_warnings(r);
  if (!d.empty()) {
    j["frame_time_s"] = {{"mean", total / static_cast<double>(d.size())},
                         {"median", percentile(d, 50)},
                         {"p95", percentile(d, 95)},
                         {"max", *std::max_element(d.begin(), d.end())},
                         {"min", *std::min_element(d.begin(), d.end())},
                         {"total", total}};
    j["cpu_time_s"] = {{"mean", cpu_total / static_cast<double>(d.size())}, {"total", cpu_total}};
    j["fps"] = total > 0 ? nlohmann::json(static_cast<double>(d.size()) / total) : nlohmann::json(nullptr);
  } else {
    j["frame_time_s"] = nullptr;
    j["cpu_time_s"] = nullptr;
    j["fps"] = nullptr;
  }
  nlohmann::json phases = nlohmann::json::object();
  for (size_t p = 0; p < r.phases.size() && p < r.phase_total_s.size(); ++p) {
    const bool concurrent = p < r.phase_concurrent.size() && r.phase_concurrent[p];
    auto& entry = phases[r.phases[p]];
    entry = {{"total_s", r.phase_total_s[p]},
             {"mean_s", d.empty() ? 0.0 : r.phase_total_s[p] / static_cast<double>(d.size())},
             {"concurrent", concurrent}};
    if (concurrent) entry["concurrent_s"] = r.phase_concurrent_s[p];
  }
  j["phases"] = phases;
  j["concurrent_unfinished"] = r.concurrent_unfinished ? nlohmann::json(*r.concurrent_unfinished) : nlohmann::json(nullptr);
  j["memory"] = {{"heap_peak_bytes", opt(r.heap_peak)},
                 {"heap_end_bytes", r.heap_end ? nlohmann::json(*r.heap_end) : nlohmann::json(nullptr)},
                 {"rss_peak_bytes", opt(r.rss_peak)},
                 {"gpu_peak_bytes", opt(r.gpu_peak)}};
  j["log"] = r.log;
  return j;
}

}  // namespace slamperf::run
