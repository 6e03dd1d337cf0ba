#include "runner/run/providers/power_measurement.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

#include "runner/common/error.h"

namespace po = boost::program_options;

namespace slamperf::run {
namespace {

void sleep_until_ns(int64_t t) {
  const int64_t now = power::monotonic_ns();
  if (t > now) std::this_thread::sleep_for(std::chrono::nanoseconds(t - now));
}

}  // namespace

PowerMeasurement::PowerMeasurement(PowerOptions options, std::shared_ptr<BoardContext> board)
    : options_(options), board_(std::move(board)) {
  board_->want_power_rails();
}

PowerMeasurement::~PowerMeasurement() {
  if (sampler_) sampler_->stop();
}

void PowerMeasurement::wait_for_samples_up_to(int64_t t_ns) const {
  // A held-backward value arrives up to one sensor period after the energy it describes.
  double slowest = 0;
  for (const auto& s : sampler_->sensors()) slowest = std::max(slowest, s.period_s);
  sleep_until_ns(t_ns + static_cast<int64_t>((slowest * 1.5 + 2.0 / sampler_->rate_hz()) * 1e9));
}

void PowerMeasurement::begin_run(const RunInfo& info) {
  info_ = info;
  auto& detection = board_->resolve();
  const auto& profile = *detection.profile;
  auto& found = detection.sensors;
  if (found.sensors.empty()) {
    std::string why;
    for (const auto& m : found.missing) why += "; " + m;
    throw UserError("--power: board " + profile.name + ": no power rail found under " + board_->sysfs_root().string() +
                    (why.empty() ? " (the profile declares none: use an external meter with --gpio-marker)" : why));
  }
  for (const auto& m : found.missing) std::fprintf(stderr, "slamperf run: power: rail %s\n", m.c_str());
  std::vector<std::string> missing_scope;
  scope_ = boards::scope_indices(profile, found.sensors, &missing_scope);
  for (const auto& m : missing_scope)
    std::fprintf(stderr, "slamperf run: power: warning: rail %s of the total is missing; total is left empty\n", m.c_str());
  if (!missing_scope.empty()) scope_.clear();
  double fastest = 1e9;
  for (const auto& s : found.sensors) fastest = std::min(fastest, s.period_s > 0 ? s.period_s : 0.01);
  const double rate = options_.rate_hz > 0 ? options_.rate_hz : std::clamp(4.0 / fastest, 20.0, 1000.0);
  for (const auto& s : found.sensors)
    if (s.kind == power::ReadingKind::power_w && s.period_s > 0 && rate < 2.0 / s.period_s)
      std::fprintf(stderr, "slamperf run: power: warning: --power-rate %.0f Hz is below twice the refresh rate of %s (%.0f Hz)\n",
                   rate, s.rail.c_str(), 1.0 / s.period_s);
  sampler_ = std::make_unique<power::PowerSampler>(std::move(found.sensors), rate);
  found.sensors.clear();
  sampler_cpus_ = sampler_->start(board_->runner_cpus());
  // Let every sensor publish one value before the idle window opens.
  wait_for_samples_up_to(power::monotonic_ns());
  if (options_.idle_baseline_s > 0) {
    idle_before_.begin_ns = power::monotonic_ns();
    sleep_until_ns(idle_before_.begin_ns + static_cast<int64_t>(options_.idle_baseline_s * 1e9));
    idle_before_.end_ns = power::monotonic_ns();
  }
}

namespace {

std::vector<power::TimeInterval> time_intervals(std::span<const FrameInterval> frames) {
  std::vector<power::TimeInterval> intervals;
  for (const auto& f : frames) intervals.push_back({f.begin_ns, f.end_ns});
  return intervals;
}

}  // namespace

void PowerMeasurement::end_algorithm(const std::string& alias, std::span<const FrameInterval> frames,
                                     nlohmann::json& summary_block) {
  frames_.add(alias, frames);
  if (!frames.empty()) wait_for_samples_up_to(frames.back().end_ns);
  const auto in = power::make_energy_inputs(sampler_->snapshot(), scope_);
  const double idle = options_.idle_baseline_s > 0 ? power::scope_idle(in, power::idle_power(in, idle_before_))
                                                   : power::kNoValue;
  summary_block["energy"] = power::energy_block(in, time_intervals(frames), idle, sampler_->cpu_percent());
}

void PowerMeasurement::end_run(nlohmann::json& summary, nlohmann::json& manifest) {
  board_->record(manifest);
  if (options_.idle_baseline_s > 0) {
    idle_after_.begin_ns = power::monotonic_ns();
    sleep_until_ns(idle_after_.begin_ns + static_cast<int64_t>(options_.idle_baseline_s * 1e9));
    idle_after_.end_ns = power::monotonic_ns();
    wait_for_samples_up_to(idle_after_.end_ns);
  }
  sampler_->stop();
  sampler_->write_csv(info_.output_dir / "power.csv");
  const auto in = power::make_energy_inputs(sampler_->snapshot(), scope_);

  // Idle: mean of the baselines before and after (same sampler, same settings).
  std::vector<double> idle(in.series.size(), power::kNoValue);
  nlohmann::json idle_json = nlohmann::json::object();
  if (options_.idle_baseline_s > 0) {
    const auto before = power::idle_power(in, idle_before_), after = power::idle_power(in, idle_after_);
    for (size_t r = 0; r < in.series.size(); ++r) {
      idle[r] = std::isnan(after[r]) ? before[r] : 0.5 * (before[r] + after[r]);
      idle_json[in.series[r].rail] = {{"before_W", power::json_number(before[r])},
                                      {"after_W", power::json_number(after[r])},
                                      {"drift_W", power::json_number(after[r] - before[r])}};
    }
  }
  const double scope_idle_W = power::scope_idle(in, idle);

  // Energy per frame, every algorithm's frames in one file.
  const auto a = power::attribute_frames(in.series, in.curves, time_intervals(frames_.frames()), in.scope);
  std::vector<std::string> columns;
  for (const auto& s : in.series) columns.push_back(power::energy_column(s.rail));
  columns.push_back("energy_total_j");
  columns.push_back("energy_resolution_limited");
  frames_.write_csv(info_.output_dir / "frame_energy.csv", columns, [&](size_t k) {
    std::vector<std::string> cells;
    for (size_t r = 0; r < in.series.size(); ++r) cells.push_back(power::format_cell(a.joules[r][k]));
    cells.push_back(power::format_cell(a.scope_joules[k]));
    cells.push_back(a.resolution_limited[k] ? "1" : "0");
    return cells;
  });

  // Final energy blocks: same frames, idle from both baselines.
  if (summary.contains("algorithms"))
    for (auto& block : summary["algorithms"]) {
      if (!block.contains("alias") || !block.contains("energy")) continue;
      const auto mine = frames_.frames_of(block["alias"].get<std::string>());
      block["energy"] = power::energy_block(in, time_intervals(mine), scope_idle_W, sampler_->cpu_percent());
    }

  nlohmann::json& m = manifest["measurements"]["power"];
  nlohmann::json rails = nlohmann::json::array();
  const auto& sensors = sampler_->sensors();
  for (size_t r = 0; r < sensors.size(); ++r) {
    const auto& s = sensors[r];
    const auto& series = in.series[r];
    const bool valid = series.invalid_since_ns == std::numeric_limits<int64_t>::max();
    rails.push_back({{"rail", s.rail}, {"driver", s.driver}, {"location", s.location},
                     {"parent", s.parent.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.parent)},
                     {"period_s", s.period_s}, {"samples", series.samples.size()},
                     {"distinct_values", in.curves[r].knots()}, {"valid", valid},
                     {"invalid_reason", valid ? nlohmann::json(nullptr) : nlohmann::json(series.invalid_reason)}});
  }
  const auto& detection = board_->resolve();
  m["rails"] = rails;
  m["missing_rails"] = detection.sensors.missing;
  nlohmann::json scope = nlohmann::json::array();
  for (size_t r : in.scope) scope.push_back(in.series[r].rail);
  m["scope_total"] = {{"rails", scope}, {"note", detection.profile->scope_note}};
  m["idle"] = {{"seconds", options_.idle_baseline_s}, {"rails", idle_json}, {"scope_W", power::json_number(scope_idle_W)}};
  m["sampler"] = {{"rate_hz", sampler_->rate_hz()}, {"achieved_hz", sampler_->achieved_rate_hz()},
                  {"cpu_percent", sampler_->cpu_percent()}, {"garbage_reads", sampler_->garbage_reads()},
                  {"cpus", sampler_cpus_}, {"sched_fifo", sampler_->realtime()}, {"clock", "CLOCK_MONOTONIC"}};
  m["raw_samples"] = "power.csv";
  m["energy_per_frame"] = "frame_energy.csv";
}

namespace {

void add_options(po::options_description& o) {
  o.add_options()
      ("power", po::bool_switch(), "sample the board's power rails and report energy per frame")
      ("power-rate", po::value<double>()->value_name("HZ"), "sampler rate (default: 4x the fastest sensor, 20..1000 Hz)")
      ("idle-baseline", po::value<double>()->value_name("SECONDS"), "idle measurement before and after the run (default 10)");
}

std::unique_ptr<Measurement> create(const po::variables_map& vm, const std::shared_ptr<BoardContext>& board) {
  const bool power = vm.count("power") && vm["power"].as<bool>();
  if (!power && (vm.count("power-rate") || vm.count("idle-baseline")))
    throw UsageError(std::string(vm.count("power-rate") ? "--power-rate" : "--idle-baseline") + " needs --power");
  if (!power) return nullptr;
  PowerOptions o;
  if (vm.count("power-rate")) {
    o.rate_hz = vm["power-rate"].as<double>();
    if (!(o.rate_hz > 0 && o.rate_hz <= 10000)) throw UsageError("--power-rate must be within (0, 10000] Hz");
  }
  if (vm.count("idle-baseline")) {
    o.idle_baseline_s = vm["idle-baseline"].as<double>();
    if (!(o.idle_baseline_s >= 0 && o.idle_baseline_s <= 600)) throw UsageError("--idle-baseline must be within 0..600 s");
  }
  return std::make_unique<PowerMeasurement>(o, board);
}

}  // namespace

MeasurementProvider power_provider() { return {"power", add_options, create}; }

}  // namespace slamperf::run
