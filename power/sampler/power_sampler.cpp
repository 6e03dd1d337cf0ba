#include "power/sampler/power_sampler.h"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "runner/common/checked_file.h"
#include "runner/common/error.h"

namespace slamperf::power {

int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

namespace {

int64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Sensor values outside this range are garbage, not power (a 10 kW SoC rail is a bad read).
bool plausible(ReadingKind kind, double v) {
  if (!std::isfinite(v)) return false;
  return kind == ReadingKind::power_w ? (v > -1.0 && v < 10'000.0) : v >= 0;
}

}  // namespace

PowerSampler::PowerSampler(std::vector<RailSensor> sensors, double rate_hz)
    : sensors_(std::move(sensors)), rate_hz_(rate_hz) {
  SLAMPERF_CHECK(rate_hz_ > 0);
  series_.resize(sensors_.size());
  last_valid_ns_.assign(sensors_.size(), 0);
  for (size_t i = 0; i < sensors_.size(); ++i) {
    series_[i].rail = sensors_[i].rail;
    series_[i].reconstruction = sensors_[i].reconstruction;
    series_[i].wrap_range = sensors_[i].wrap_range;
    series_[i].period_s = sensors_[i].period_s;
    series_[i].samples.reserve(1 << 16);
  }
}

PowerSampler::~PowerSampler() { stop(); }

std::vector<int> PowerSampler::start(const std::vector<int>& cpus) {
  SLAMPERF_CHECK(!running_.load());
  cpus_ = cpus;
  running_ = true;
  start_ns_ = monotonic_ns();
  thread_ = std::thread([this] { loop(); });
  // Lowest real-time priority: a few preads per period, but on time even when the measured
  // algorithm saturates the CPUs. Without the privilege it stays a normal thread.
  sched_param param{};
  param.sched_priority = 1;
  realtime_ = pthread_setschedparam(thread_.native_handle(), SCHED_FIFO, &param) == 0;
  if (!cpus_.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int c : cpus_) CPU_SET(c, &set);
    if (pthread_setaffinity_np(thread_.native_handle(), sizeof set, &set) != 0) cpus_.clear();
  }
  return cpus_;
}

void PowerSampler::stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
  stop_ns_ = monotonic_ns();
}

void PowerSampler::record(size_t rail, int64_t t_ns, ReadStatus status, double value) {
  RailSeries& s = series_[rail];
  if (s.invalid_since_ns != std::numeric_limits<int64_t>::max()) return;
  const RailSensor& sensor = sensors_[rail];
  if (status == ReadStatus::ok && plausible(sensor.kind, value)) {
    s.samples.push_back({t_ns, value});
    last_valid_ns_[rail] = t_ns;
    return;
  }
  if (status == ReadStatus::error || status == ReadStatus::vanished) {
    s.invalid_since_ns = last_valid_ns_[rail] ? last_valid_ns_[rail] : t_ns;
    s.invalid_reason = status == ReadStatus::error ? "read failed (sensor vanished?)"
                                                   : "sensor file removed (sensor vanished)";
    return;
  }
  garbage_reads_.fetch_add(1, std::memory_order_relaxed);
  // A garbage read now and then is a read racing a rewrite; only garbage for 10 periods
  // (at least 1 s) means the rail is gone.
  const int64_t since = last_valid_ns_[rail] ? last_valid_ns_[rail] : start_ns_.load();
  const auto limit = static_cast<int64_t>(std::max(1.0, 10 * sensor.period_s) * 1e9);
  if (t_ns - since > limit) {
    s.invalid_since_ns = since;
    s.invalid_reason = "garbage values only";
  }
}

void PowerSampler::loop() {
  const auto interval = static_cast<int64_t>(1e9 / rate_hz_);
  int64_t next = monotonic_ns();
  std::vector<double> values(sensors_.size());
  std::vector<ReadStatus> status(sensors_.size());
  std::vector<int64_t> stamps(sensors_.size());
  while (running_.load(std::memory_order_relaxed)) {
    // One clock read between consecutive reads: each stamp is the midpoint of its read.
    int64_t before = monotonic_ns();
    for (size_t i = 0; i < sensors_.size(); ++i) {
      status[i] = sensors_[i].reader->read(values[i]);
      const int64_t after = monotonic_ns();
      stamps[i] = before + (after - before) / 2;
      before = after;
    }
    {
      std::lock_guard lock(mutex_);
      for (size_t i = 0; i < sensors_.size(); ++i) record(i, stamps[i], status[i], values[i]);
    }
    // The thread's CPU clock is a system call: refresh it every 32 sweeps (and at the end).
    if ((sweeps_.fetch_add(1, std::memory_order_relaxed) & 31) == 0)
      thread_cpu_ns_.store(thread_cpu_ns(), std::memory_order_relaxed);
    next += interval;
    const int64_t now = monotonic_ns();
    if (next < now - interval) next = now;  // fell behind: skip, do not burst
    timespec ts{static_cast<time_t>(next / 1'000'000'000), static_cast<long>(next % 1'000'000'000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  }
  thread_cpu_ns_.store(thread_cpu_ns(), std::memory_order_relaxed);
}

std::vector<RailSeries> PowerSampler::snapshot() const {
  std::lock_guard lock(mutex_);
  return series_;
}

double PowerSampler::cpu_percent() const {
  const int64_t end = running_.load() ? monotonic_ns() : stop_ns_.load();
  const int64_t wall = end - start_ns_.load();
  return wall > 0 ? 100.0 * static_cast<double>(thread_cpu_ns_.load()) / static_cast<double>(wall) : 0;
}

double PowerSampler::achieved_rate_hz() const {
  const int64_t end = running_.load() ? monotonic_ns() : stop_ns_.load();
  const int64_t wall = end - start_ns_.load();
  return wall > 0 ? static_cast<double>(sweeps_.load()) * 1e9 / static_cast<double>(wall) : 0;
}

void PowerSampler::write_csv(const std::filesystem::path& path) const {
  // Built whole, then written through a checked rename: a full disk names the file and the
  // reason instead of leaving a torn power.csv that a report would plot.
  std::ostringstream out;
  out.precision(12);
  out << "t_ns,rail,value,unit\n";
  {
    std::lock_guard lock(mutex_);
    for (size_t i = 0; i < series_.size(); ++i) {
      const char* unit = sensors_[i].kind == ReadingKind::power_w ? "W" : "J";
      for (const auto& s : series_[i].samples)
        out << s.t_ns << ',' << series_[i].rail << ',' << s.value << ',' << unit << '\n';
    }
  }
  write_file_atomic(path, out.str());
}

}  // namespace slamperf::power
