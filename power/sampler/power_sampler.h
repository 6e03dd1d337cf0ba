// The power sampler: one thread that reads every rail at a fixed rate from held-open files
// and timestamps each read on CLOCK_MONOTONIC (the clock frame boundaries use), so samples
// and frames share one timebase (docs/power.md, energy per frame).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "power/attribution/frame_energy.h"
#include "power/sensor/rail_sensor.h"

namespace slamperf::power {

int64_t monotonic_ns();

class PowerSampler {
 public:
  PowerSampler(std::vector<RailSensor> sensors, double rate_hz);
  ~PowerSampler();
  PowerSampler(const PowerSampler&) = delete;
  PowerSampler& operator=(const PowerSampler&) = delete;

  // Starts the thread; `cpus` (may be empty) is where it may run, e.g. outside the measured
  // cluster. Returns the CPUs it was actually bound to (empty: not bound).
  std::vector<int> start(const std::vector<int>& cpus = {});
  void stop();

  const std::vector<RailSensor>& sensors() const { return sensors_; }
  double rate_hz() const { return rate_hz_; }
  // Copy of everything recorded so far (the thread keeps running).
  std::vector<RailSeries> snapshot() const;
  // CPU time of the sampler thread as a percentage of one core over its running time.
  double cpu_percent() const;
  // Sweeps (reads of every rail) per second actually achieved.
  double achieved_rate_hz() const;
  uint64_t garbage_reads() const { return garbage_reads_.load(); }
  // Whether the thread got SCHED_FIFO (root/CAP_SYS_NICE): deadlines then survive a loaded CPU.
  bool realtime() const { return realtime_; }

  // All raw samples as "t_ns,rail,value,unit" (unit W for power rails, J for counters).
  void write_csv(const std::filesystem::path& path) const;

 private:
  void loop();
  void record(size_t rail, int64_t t_ns, ReadStatus status, double value);

  std::vector<RailSensor> sensors_;
  double rate_hz_;
  mutable std::mutex mutex_;
  std::vector<RailSeries> series_;
  std::vector<int64_t> last_valid_ns_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::vector<int> cpus_;
  bool realtime_ = false;
  std::atomic<int64_t> start_ns_{0}, stop_ns_{0}, thread_cpu_ns_{0};
  std::atomic<uint64_t> sweeps_{0}, garbage_reads_{0};
};

}  // namespace slamperf::power
