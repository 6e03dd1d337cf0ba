#include "measurement/board_measurement.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <new>

#include "common/error.h"
#include "detect/board_detect.h"
#include "gpumem/nvmap.h"

namespace slamperf::power {

namespace {

void sleep_until_ns(int64_t t) {
  const int64_t now = monotonic_ns();
  if (t > now) std::this_thread::sleep_for(std::chrono::nanoseconds(t - now));
}

nlohmann::json cpu_states_json(const std::filesystem::path& root) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : boards::read_cpu_states(root))
    j.push_back({{"cpu", c.cpu}, {"governor", c.governor}, {"cur_khz", c.cur_khz},
                 {"max_khz", c.max_khz}, {"capacity", c.capacity}});
  return j;
}

nlohmann::json temperatures_json(const std::filesystem::path& root) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& t : boards::read_temperatures(root)) j[t.zone] = t.celsius;
  return j;
}

// Written by the child (its pid), read by the parent's nvmap poller: shared across fork.
struct SharedChild {
  std::atomic<int> pid{0};
};

}  // namespace

struct BoardMeasurement::State {
  boards::Detection detection;
  std::unique_ptr<PowerSampler> sampler;
  std::vector<size_t> scope;
  std::vector<int> sampler_cpus;
  run::RunInfo info;
  TimeInterval idle_before{}, idle_after{};
  // Pinning: chosen in the parent, applied in each child.
  std::optional<CpuTopology> topology;
  std::optional<CpuChoice> choice;
  std::vector<int> bound;
  std::string bind_error;
  // Child side.
  std::unique_ptr<FrameCounters> counters;
  std::unique_ptr<FrameMarker> marker;
  // GPU memory from nvmap: (t_ns, bytes) of the running child, polled at 10 Hz.
  SharedChild* child = nullptr;
  std::thread nvmap_thread;
  std::atomic<bool> nvmap_running{false};
  std::mutex nvmap_mutex;
  std::vector<std::pair<int64_t, int64_t>> nvmap_samples;
  bool nvmap_available = false;
  std::map<std::string, size_t> algorithm_index;
  nlohmann::json cpus_at_start, temperatures_at_start;
};

BoardMeasurement::BoardMeasurement(BoardMeasurementOptions options)
    : options_(std::move(options)), s_(std::make_unique<State>()) {}

BoardMeasurement::~BoardMeasurement() {
  if (s_->nvmap_running.exchange(false) && s_->nvmap_thread.joinable()) s_->nvmap_thread.join();
  if (s_->sampler) s_->sampler->stop();
  if (s_->child) munmap(s_->child, sizeof(SharedChild));
}

void BoardMeasurement::begin_run(const run::RunInfo& info) {
  s_->info = info;
  s_->detection = boards::detect_board(options_.sysfs_root, options_.board, options_.power);
  const auto& profile = *s_->detection.profile;
  s_->cpus_at_start = cpu_states_json(options_.sysfs_root);
  s_->temperatures_at_start = temperatures_json(options_.sysfs_root);

  if (options_.pin) {
    s_->topology = options_.topology_xml.empty() ? CpuTopology::load_system()
                                                 : CpuTopology::load_xml(options_.topology_xml);
    std::vector<std::pair<std::string, std::vector<int>>> clusters;
    for (const auto& c : profile.clusters) clusters.emplace_back(c.name, c.cpus);
    s_->choice = choose_cpus(*s_->topology, parse_pin(*options_.pin), clusters, profile.name);
  }
  if (options_.gpio_marker) {
    const GpioLine line = parse_gpio_line(*options_.gpio_marker);
    // Requested in the parent so a wrong chip/line fails before any algorithm runs; the
    // children inherit the request (fd and handle) across fork.
    s_->marker = options_.marker_factory ? options_.marker_factory(line) : open_gpio_marker(line);
  }
  void* shared = mmap(nullptr, sizeof(SharedChild), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared != MAP_FAILED) s_->child = new (shared) SharedChild();
  s_->nvmap_available = read_nvmap(options_.sysfs_root, 0).has_value();
  if (s_->nvmap_available && s_->child) {
    s_->nvmap_running = true;
    s_->nvmap_thread = std::thread([this] {
      while (s_->nvmap_running.load()) {
        const int pid = s_->child->pid.load();
        if (pid > 0)
          if (auto u = read_nvmap(options_.sysfs_root, pid)) {
            std::lock_guard lock(s_->nvmap_mutex);
            s_->nvmap_samples.emplace_back(monotonic_ns(), u->process_bytes);
          }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  }
  if (!options_.power) return;

  auto& found = s_->detection.sensors;
  if (found.sensors.empty()) {
    std::string why;
    for (const auto& m : found.missing) why += "; " + m;
    throw UserError("--power: board " + profile.name + ": no power rail found under " +
                    options_.sysfs_root.string() + (why.empty() ? " (the profile declares none: use an external meter with --gpio-marker)" : why));
  }
  for (const auto& m : found.missing) std::fprintf(stderr, "slamperf run: power: rail %s\n", m.c_str());
  std::vector<std::string> missing_scope;
  s_->scope = boards::scope_indices(profile, found.sensors, &missing_scope);
  for (const auto& m : missing_scope)
    std::fprintf(stderr, "slamperf run: power: warning: rail %s of the total is missing; total is left empty\n", m.c_str());
  if (!missing_scope.empty()) s_->scope.clear();
  double fastest = 1e9;
  for (const auto& s : found.sensors) fastest = std::min(fastest, s.period_s > 0 ? s.period_s : 0.01);
  double rate = options_.rate_hz > 0 ? options_.rate_hz : std::clamp(4.0 / fastest, 20.0, 1000.0);
  for (const auto& s : found.sensors)
    if (s.kind == ReadingKind::power_w && s.period_s > 0 && rate < 2.0 / s.period_s)
      std::fprintf(stderr, "slamperf run: power: warning: --power-rate %.0f Hz is below twice the refresh rate of %s (%.0f Hz)\n",
                   rate, s.rail.c_str(), 1.0 / s.period_s);
  s_->sampler = std::make_unique<PowerSampler>(std::move(found.sensors), rate);
  found.sensors.clear();
  s_->sampler_cpus = s_->sampler->start(s_->choice ? s_->choice->others : std::vector<int>{});
  // Let every sensor publish one value before the idle window opens.
  double slowest = 0;
  for (const auto& s : s_->sampler->sensors()) slowest = std::max(slowest, s.period_s);
  sleep_until_ns(monotonic_ns() + static_cast<int64_t>((slowest * 1.5 + 2.0 / rate) * 1e9));
  if (options_.idle_baseline_s > 0) {
    s_->idle_before.begin_ns = monotonic_ns();
    sleep_until_ns(s_->idle_before.begin_ns + static_cast<int64_t>(options_.idle_baseline_s * 1e9));
    s_->idle_before.end_ns = monotonic_ns();
  }
}

void BoardMeasurement::child_setup(const std::string&) {
  if (s_->child) s_->child->pid.store(static_cast<int>(getpid()));
  if (s_->choice) {
    s_->bind_error = s_->topology->bind_process(s_->choice->cpus);
    s_->bound = s_->topology->current_binding();
    if (!s_->bind_error.empty())
      std::fprintf(stderr, "slamperf run: pin: warning: %s; running unpinned\n", s_->bind_error.c_str());
  }
  if (!options_.papi_events.empty()) {
    auto api = options_.papi_factory ? options_.papi_factory() : make_system_papi();
    s_->counters = std::make_unique<FrameCounters>(std::move(api), options_.papi_events);
    s_->counters->setup();
    for (const auto& w : s_->counters->warnings())
      std::fprintf(stderr, "slamperf run: papi: warning: %s; the run continues without it\n", w.c_str());
  }
}

std::vector<std::string> BoardMeasurement::counter_columns() const {
  std::vector<std::string> cols;
  for (const auto& e : options_.papi_events) cols.push_back("papi_" + e);
  return cols;
}

void BoardMeasurement::child_frame_begin() {
  if (s_->counters) s_->counters->frame_begin();
  if (s_->marker) s_->marker->set(true);
}

void BoardMeasurement::child_frame_end(std::span<int64_t> values) {
  if (s_->marker) s_->marker->set(false);
  if (s_->counters) s_->counters->frame_end(values);
}

nlohmann::json BoardMeasurement::child_report() const {
  nlohmann::json j = nlohmann::json::object();
  if (s_->choice) {
    j["binding"] = {{"requested", *options_.pin}, {"cpus", s_->choice->cpus}, {"source", s_->choice->source},
                    {"bound_cpus", s_->bound}, {"error", s_->bind_error.empty() ? nlohmann::json(nullptr)
                                                                               : nlohmann::json(s_->bind_error)}};
  }
  if (s_->counters) {
    j["papi"] = {{"events", s_->counters->events()}, {"counting", s_->counters->counting()},
                 {"warnings", s_->counters->warnings()},
                 {"perf_event_paranoid", s_->counters->paranoid_level()}};
  }
  if (s_->marker) j["gpio_marker"] = s_->marker->description();
  return j;
}

void BoardMeasurement::end_algorithm(const std::string& alias, std::span<const run::FrameInterval> frames,
                                     nlohmann::json& summary_block) {
  if (s_->child) s_->child->pid.store(0);
  if (!s_->sampler) return;
  std::vector<TimeInterval> intervals;
  for (const auto& f : frames) intervals.push_back({f.begin_ns, f.end_ns});
  // A held-backward value arrives up to one sensor period after the energy it describes.
  if (!intervals.empty()) {
    double slowest = 0;
    for (const auto& s : s_->sampler->sensors()) slowest = std::max(slowest, s.period_s);
    sleep_until_ns(intervals.back().end_ns + static_cast<int64_t>((slowest * 1.5 + 2.0 / s_->sampler->rate_hz()) * 1e9));
  }
  const auto in = make_energy_inputs(s_->sampler->snapshot(), s_->scope);
  const double idle = options_.idle_baseline_s > 0 ? scope_idle(in, idle_power(in, s_->idle_before)) : kNoValue;
  summary_block["energy"] = energy_block(in, intervals, idle, s_->sampler->cpu_percent());
  s_->algorithm_index[alias] = s_->algorithm_index.size();
}

void BoardMeasurement::end_run(run::FrameTable& table, nlohmann::json& summary, nlohmann::json& manifest) {
  if (s_->nvmap_running.exchange(false) && s_->nvmap_thread.joinable()) s_->nvmap_thread.join();
  nlohmann::json& m = manifest["measurements"]["power"];
  const auto& d = s_->detection;
  m["board"] = d.profile->name;
  m["device_tree_model"] = d.model;
  m["detection"] = d.reason;
  m["sysfs_root"] = options_.sysfs_root.string();
  m["cpus_at_start"] = s_->cpus_at_start;
  m["cpus_at_end"] = cpu_states_json(options_.sysfs_root);
  m["temperatures_at_start"] = s_->temperatures_at_start;
  m["temperatures_at_end"] = temperatures_json(options_.sysfs_root);
  if (s_->choice)
    m["binding"] = {{"requested", *options_.pin}, {"algorithm_cpus", s_->choice->cpus},
                    {"source", s_->choice->source}, {"sampler_cpus", s_->sampler_cpus}};
  m["gpu_memory"] = {{"plugin_reported", "frames.csv gpu_bytes (host->gpu_memory)"},
                     {"board_reader", s_->nvmap_available ? nlohmann::json(kNvmapSource) : nlohmann::json(nullptr)}};

  const int ci_alg = table.column("algorithm"), ci_begin = table.column("begin_ns"), ci_end = table.column("end_ns");
  if (s_->nvmap_available && ci_begin >= 0 && ci_end >= 0) {
    std::vector<std::string> col;
    std::lock_guard lock(s_->nvmap_mutex);
    for (const auto& row : table.rows) {
      const int64_t end = std::stoll(row[static_cast<size_t>(ci_end)]);
      // Latest poll at or before the frame's end.
      auto it = std::upper_bound(s_->nvmap_samples.begin(), s_->nvmap_samples.end(), std::make_pair(end, INT64_MAX));
      col.push_back(it == s_->nvmap_samples.begin() ? "" : std::to_string(std::prev(it)->second));
    }
    table.add_column("gpu_nvmap_bytes", std::move(col));
  }
  if (!s_->sampler) return;

  if (options_.idle_baseline_s > 0) {
    s_->idle_after.begin_ns = monotonic_ns();
    sleep_until_ns(s_->idle_after.begin_ns + static_cast<int64_t>(options_.idle_baseline_s * 1e9));
    s_->idle_after.end_ns = monotonic_ns();
    double slowest = 0;
    for (const auto& s : s_->sampler->sensors()) slowest = std::max(slowest, s.period_s);
    sleep_until_ns(s_->idle_after.end_ns + static_cast<int64_t>((slowest * 1.5 + 2.0 / s_->sampler->rate_hz()) * 1e9));
  }
  s_->sampler->stop();
  s_->sampler->write_csv(s_->info.output_dir / "power.csv");
  const auto in = make_energy_inputs(s_->sampler->snapshot(), s_->scope);

  // Idle: mean of the baselines before and after (same sampler, same settings).
  std::vector<double> idle(in.series.size(), kNoValue);
  nlohmann::json idle_json = nlohmann::json::object();
  if (options_.idle_baseline_s > 0) {
    const auto before = idle_power(in, s_->idle_before), after = idle_power(in, s_->idle_after);
    for (size_t r = 0; r < in.series.size(); ++r) {
      idle[r] = std::isnan(after[r]) ? before[r] : 0.5 * (before[r] + after[r]);
      idle_json[in.series[r].rail] = {{"before_W", json_number(before[r])}, {"after_W", json_number(after[r])},
                                      {"drift_W", json_number(after[r] - before[r])}};
    }
  }
  const double scope_idle_W = scope_idle(in, idle);

  // Per-frame columns, for every algorithm's rows.
  std::vector<TimeInterval> rows;
  if (ci_begin >= 0 && ci_end >= 0)
    for (const auto& row : table.rows)
      rows.push_back({std::stoll(row[static_cast<size_t>(ci_begin)]), std::stoll(row[static_cast<size_t>(ci_end)])});
  const auto a = attribute_frames(in.series, in.curves, rows, in.scope);
  for (size_t r = 0; r < in.series.size(); ++r) {
    std::vector<std::string> col;
    for (double j : a.joules[r]) col.push_back(format_cell(j));
    table.add_column(energy_column(in.series[r].rail), std::move(col));
  }
  std::vector<std::string> total, limited;
  for (size_t f = 0; f < rows.size(); ++f) {
    total.push_back(format_cell(a.scope_joules[f]));
    limited.push_back(a.resolution_limited[f] ? "1" : "0");
  }
  table.add_column("energy_total_j", std::move(total));
  table.add_column("energy_resolution_limited", std::move(limited));

  // Final energy blocks: same frames, idle from both baselines.
  if (summary.contains("algorithms") && ci_alg >= 0)
    for (auto& block : summary["algorithms"]) {
      if (!block.contains("alias") || !block.contains("energy")) continue;
      std::vector<TimeInterval> mine;
      for (size_t k = 0; k < table.rows.size(); ++k)
        if (table.rows[k][static_cast<size_t>(ci_alg)] == block["alias"].get<std::string>()) mine.push_back(rows[k]);
      block["energy"] = energy_block(in, mine, scope_idle_W, s_->sampler->cpu_percent());
    }

  nlohmann::json rails = nlohmann::json::array();
  const auto& sensors = s_->sampler->sensors();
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
  m["rails"] = rails;
  m["missing_rails"] = d.sensors.missing;
  nlohmann::json scope = nlohmann::json::array();
  for (size_t r : in.scope) scope.push_back(in.series[r].rail);
  m["scope_total"] = {{"rails", scope}, {"note", d.profile->scope_note}};
  m["idle"] = {{"seconds", options_.idle_baseline_s}, {"rails", idle_json}, {"scope_W", json_number(scope_idle_W)}};
  m["sampler"] = {{"rate_hz", s_->sampler->rate_hz()}, {"achieved_hz", s_->sampler->achieved_rate_hz()},
                  {"cpu_percent", s_->sampler->cpu_percent()}, {"garbage_reads", s_->sampler->garbage_reads()},
                  {"cpus", s_->sampler_cpus}, {"sched_fifo", s_->sampler->realtime()}, {"clock", "CLOCK_MONOTONIC"}};
  m["raw_samples"] = "power.csv";
}

}  // namespace slamperf::power
