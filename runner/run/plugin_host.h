// The slamperf_host services of one plugin instance: parameter declaration and getters over a
// ParamStore, logging into the run record, named phase timers (per frame, and concurrent ones
// that end on a plugin's own thread) and GPU memory reporting.
// Phase and GPU calls are on the hot path: no allocation, no I/O.
#pragma once

#include <slamperf/plugin.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "runner/run/child_protocol.h"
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

  static constexpr size_t kMaxOpenTickets = SLAMPERF_MAX_OPEN_CONCURRENT_PHASES;

  const std::vector<std::string>& phase_names() const { return phase_names_; }
  // Hot path: zero the per-frame phase times and the GPU peak; concurrent phases begun until
  // end_frame() belong to `frame`.
  void begin_frame(int64_t frame);
  void end_frame() { current_frame_ = -1; }
  // [runner thread] Moves the concurrent phase work ended so far into `out` (room for
  // kMaxOpenTickets) and frees its tickets; returns how many. No allocation.
  size_t drain_concurrent(std::span<ConcurrentPhaseWire> out);
  // Tickets begun and not yet drained as ended (after a final drain: unfinished work).
  size_t open_tickets() const { return open_tickets_; }
  bool ran_concurrently(size_t phase) const { return phase_concurrent_[phase]; }
  // concurrent_phase_end/start calls with an unknown or already ended ticket (never logged
  // from the plugin's thread; also in misuse_count()).
  uint64_t concurrent_ticket_misuse_count() const { return ticket_misuse_.load(std::memory_order_relaxed); }
  int64_t phase_ns(size_t phase) const { return phase_frame_ns_[phase]; }
  int64_t gpu_live_bytes() const { return gpu_live_.load(std::memory_order_relaxed); }
  int64_t gpu_peak_bytes() const { return gpu_peak_.load(std::memory_order_relaxed); }
  // Count of API misuses (nested or unbalanced phases, ...), reported after the run.
  uint64_t misuse_count() const {
    return misuse_.load(std::memory_order_relaxed) + ticket_misuse_.load(std::memory_order_relaxed);
  }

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
  static int32_t concurrent_phase_begin(const slamperf_host* h, int32_t phase);
  static void concurrent_phase_end(const slamperf_host* h, int32_t ticket);
  static void concurrent_phase_start(const slamperf_host* h, int32_t ticket);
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
  // A ticket's slot: `word` = (ticket << 32) | TicketState. Only the runner thread moves a
  // slot Free -> Open and Ended -> Free; concurrent_phase_end moves Open -> Ending -> Ended
  // and concurrent_phase_start Open -> Starting -> Open, each with a compare-exchange on the
  // whole word, so a stale ticket never touches a reused slot's work.
  enum TicketState : uint32_t { Free = 0, Open = 1, Ending = 2, Ended = 3, Starting = 4 };
  struct TicketSlot {
    std::atomic<uint64_t> word{0};
    int64_t frame = -1;
    int64_t begin_ns = 0;  // rewritten by concurrent_phase_start while it holds Starting
    int64_t end_ns = 0;    // written by the ending thread before it publishes Ended
    int32_t phase = -1;
    uint32_t generation = 0;  // runner thread only
  };
  std::array<TicketSlot, kMaxOpenTickets> tickets_{};
  size_t next_ticket_slot_ = 0, open_tickets_ = 0;
  int64_t current_frame_ = -1;
  std::array<bool, kMaxPhases> phase_concurrent_{};
  std::atomic<uint64_t> ticket_misuse_{0};
  std::atomic<int64_t> gpu_live_{0};
  std::atomic<int64_t> gpu_peak_{0};
  std::atomic<uint64_t> misuse_{0};
};

int64_t monotonic_ns();

}  // namespace slamperf::run
