// The slamperf_host services of one plugin instance: parameter declaration and getters over a
// ParamStore, logging into the run record, named phase timers and GPU memory reporting.
// Phase and GPU calls are on the hot path: no allocation, no I/O.
#pragma once

#include <slamperf/plugin.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "runner/run/param_store.h"

namespace slamperf::run {

class PluginHost {
 public:
  static constexpr size_t kMaxPhases = 32;
  enum class Stage { Configure, Init, Running };
  // Receives plugin log messages; must not throw.
  using LogSink = std::function<void(uint32_t level, const char* message)>;

  // `params` must outlive the host. With `declarations_frozen` (the child process, after the
  // parent validated the parameters), declare_param only checks that the name is known.
  PluginHost(ParamStore& params, bool declarations_frozen, std::string output_dir, LogSink log);
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;

  const slamperf_host* raw() const { return &host_; }
  void set_stage(Stage stage) { stage_ = stage; }

  const std::vector<std::string>& phase_names() const { return phase_names_; }
  // Hot path: zero the per-frame phase times and the GPU peak.
  void begin_frame();
  int64_t phase_ns(size_t phase) const { return phase_frame_ns_[phase]; }
  int64_t gpu_live_bytes() const { return gpu_live_.load(std::memory_order_relaxed); }
  int64_t gpu_peak_bytes() const { return gpu_peak_.load(std::memory_order_relaxed); }
  // Count of API misuses (nested or unbalanced phases, ...), reported after the run.
  uint64_t misuse_count() const { return misuse_.load(std::memory_order_relaxed); }

 private:
  static PluginHost& self(const slamperf_host* h) { return *static_cast<PluginHost*>(h->host_data); }
  static bool declare_param(const slamperf_host* h, const slamperf_param_decl* decl);
  static bool get_bool(const slamperf_host* h, const char* name, bool* out);
  static bool get_int(const slamperf_host* h, const char* name, int64_t* out);
  static bool get_double(const slamperf_host* h, const char* name, double* out);
  static const char* get_string(const slamperf_host* h, const char* name);
  static int64_t get_int_vector(const slamperf_host* h, const char* name, int64_t* out, size_t cap);
  static int64_t get_double_vector(const slamperf_host* h, const char* name, double* out, size_t cap);
  static void log(const slamperf_host* h, uint32_t level, const char* message);
  static int32_t add_phase(const slamperf_host* h, const char* name);
  static void phase_begin(const slamperf_host* h, int32_t phase);
  static void phase_end(const slamperf_host* h, int32_t phase);
  static void gpu_memory(const slamperf_host* h, int64_t delta);
  static const char* output_dir(const slamperf_host* h);

  const Param* typed(const char* name, std::initializer_list<slamperf_param_type> types) const;
  void misuse(const char* what);

  slamperf_host host_{};
  ParamStore& params_;
  bool frozen_;
  std::string output_dir_;
  LogSink log_;
  Stage stage_ = Stage::Configure;
  std::vector<std::string> phase_names_;
  std::array<int64_t, kMaxPhases> phase_frame_ns_{};
  std::array<int64_t, kMaxPhases> phase_started_ns_{};
  std::array<bool, kMaxPhases> phase_open_{};
  std::atomic<int64_t> gpu_live_{0};
  std::atomic<int64_t> gpu_peak_{0};
  std::atomic<uint64_t> misuse_{0};
};

int64_t monotonic_ns();

}  // namespace slamperf::run
