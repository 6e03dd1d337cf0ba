#include "runner/run/plugin_host.h"

#include <time.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include "runner/run/heap_counters.h"

namespace slamperf::run {

int64_t monotonic_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

PluginHost::PluginHost(ParamStore& params, bool declarations_frozen, std::string output_dir,
                       LogSink log)
    : params_(params), frozen_(declarations_frozen), output_dir_(std::move(output_dir)),
      log_(std::move(log)) {
  host_.struct_size = sizeof(host_);
  host_.abi = {SLAMPERF_ABI_VERSION_MAJOR, SLAMPERF_ABI_VERSION_MINOR};
  host_.host_data = this;
  host_.declare_param = &PluginHost::declare_param;
  host_.get_bool = &PluginHost::get_bool;
  host_.get_int = &PluginHost::get_int;
  host_.get_double = &PluginHost::get_double;
  host_.get_string = &PluginHost::get_string;
  host_.get_int_vector = &PluginHost::get_int_vector;
  host_.get_double_vector = &PluginHost::get_double_vector;
  host_.log = &PluginHost::log;
  host_.add_phase = &PluginHost::add_phase;
  host_.phase_begin = &PluginHost::phase_begin;
  host_.phase_end = &PluginHost::phase_end;
  host_.gpu_memory = &PluginHost::gpu_memory;
  host_.output_dir = &PluginHost::output_dir;
  host_.concurrent_phase_begin = &PluginHost::concurrent_phase_begin;
  host_.concurrent_phase_end = &PluginHost::concurrent_phase_end;
  host_.concurrent_phase_start = &PluginHost::concurrent_phase_start;
  phase_names_.reserve(kMaxPhases);
}

void PluginHost::begin_frame(int64_t frame) {
  current_frame_ = frame;
  std::fill(phase_frame_ns_.begin(), phase_frame_ns_.begin() + phase_names_.size(), 0);
  gpu_peak_.store(gpu_live_.load(std::memory_order_relaxed), std::memory_order_relaxed);
}

void PluginHost::misuse(const char* what) {
  if (misuse_.fetch_add(1, std::memory_order_relaxed) < 5 && log_) {
    heap::Scope runner(true);
    log_(SLAMPERF_LOG_PLUGIN_MISBEHAVING, what);
  }
}

bool PluginHost::declare_param(const slamperf_host* h, const slamperf_param_decl* decl) {
  auto& s = self(h);
  heap::Scope runner(true);
  if (s.stage_ != Stage::Configure || !decl) {
    s.misuse("declare_param called outside configure");
    return false;
  }
  if (s.frozen_) {
    if (decl->name && s.params_.find(decl->name)) return true;
    s.misuse("declare_param: parameter not declared in the validation pass");
    return false;
  }
  std::string error;
  if (!s.params_.declare(*decl, error)) {
    if (s.log_) s.log_(SLAMPERF_LOG_PLUGIN_MISBEHAVING, ("declare_param: " + error).c_str());
    return false;
  }
  return true;
}

const Param* PluginHost::typed(const char* name,
                               std::initializer_list<slamperf_param_type> types) const {
  if (!name) return nullptr;
  const Param* p = params_.find(name);
  if (!p) return nullptr;
  for (auto t : types)
    if (p->decl.type == t) return p;
  return nullptr;
}

bool PluginHost::get_bool(const slamperf_host* h, const char* name, bool* out) {
  const Param* p = self(h).typed(name, {SLAMPERF_PARAM_BOOL});
  if (!p || !out) return false;
  *out = p->value.b;
  return true;
}

bool PluginHost::get_int(const slamperf_host* h, const char* name, int64_t* out) {
  const Param* p = self(h).typed(name, {SLAMPERF_PARAM_INT});
  if (!p || !out) return false;
  *out = p->value.i;
  return true;
}

bool PluginHost::get_double(const slamperf_host* h, const char* name, double* out) {
  const Param* p = self(h).typed(name, {SLAMPERF_PARAM_DOUBLE, SLAMPERF_PARAM_FLOAT});
  if (!p || !out) return false;
  *out = p->value.d;
  return true;
}

const char* PluginHost::get_string(const slamperf_host* h, const char* name) {
  const Param* p = self(h).typed(name, {SLAMPERF_PARAM_STRING});
  return p ? p->value.s.c_str() : nullptr;
}

int64_t PluginHost::get_int_vector(const slamperf_host* h, const char* name, int64_t* out,
                                   size_t cap) {
  const Param* p = self(h).typed(name, {SLAMPERF_PARAM_INT_VECTOR});
  if (!p) return -1;
  const auto& v = p->value.iv;
  if (out) std::copy_n(v.begin(), std::min(cap, v.size()), out);
  return static_cast<int64_t>(v.size());
}

int64_t PluginHost::get_double_vector(const slamperf_host* h, const char* name, double* out,
                                      size_t cap) {
  const Param* p = self(h).typed(name, {SLAMPERF_PARAM_DOUBLE_VECTOR});
  if (!p) return -1;
  const auto& v = p->value.dv;
  if (out) std::copy_n(v.begin(), std::min(cap, v.size()), out);
  return static_cast<int64_t>(v.size());
}

void PluginHost::log(const slamperf_host* h, uint32_t level, const char* message) {
  auto& s = self(h);
  heap::Scope runner(true);
  if (s.log_) s.log_(level, message ? message : "");
}

int32_t PluginHost::add_phase(const slamperf_host* h, const char* name) {
  auto& s = self(h);
  heap::Scope runner(true);
  if (s.stage_ != Stage::Init || !name || !*name) {
    s.misuse("add_phase called outside init or without a name");
    return -1;
  }
  for (size_t i = 0; i < s.phase_names_.size(); ++i)
    if (s.phase_names_[i] == name) return static_cast<int32_t>(i);
  if (s.phase_names_.size() >= kMaxPhases) {
    s.misuse("add_phase: too many phases");
    return -1;
  }
  std::string clean;
  for (const char* c = name; *c; ++c)
    clean += (std::isalnum(static_cast<unsigned char>(*c)) || *c == '-' || *c == '_') ? *c : '_';
  s.phase_names_.push_back(clean);
  return static_cast<int32_t>(s.phase_names_.size() - 1);
}

void PluginHost::phase_begin(const slamperf_host* h, int32_t phase) {
  auto& s = self(h);
  if (phase < 0 || static_cast<size_t>(phase) >= s.phase_names_.size()) return s.misuse("phase_begin: unknown phase id");
  if (s.phase_open_[phase]) return s.misuse("phase_begin: phase already open (nested)");
  s.phase_open_[phase] = true;
  s.phase_started_ns_[phase] = monotonic_ns();
}

void PluginHost::phase_end(const slamperf_host* h, int32_t phase) {
  int64_t now = monotonic_ns();
  auto& s = self(h);
  if (phase < 0 || static_cast<size_t>(phase) >= s.phase_names_.size()) return s.misuse("phase_end: unknown phase id");
  if (!s.phase_open_[phase]) return s.misuse("phase_end: phase not open");
  s.phase_open_[phase] = false;
  s.phase_frame_ns_[phase] += now - s.phase_started_ns_[phase];
}

namespace {
// Tickets are generation * kMaxOpenTickets + slot, kept below INT32_MAX.
constexpr uint32_t kTicketGenerations = static_cast<uint32_t>(INT32_MAX / PluginHost::kMaxOpenTickets);
uint64_t ticket_word(int32_t ticket, uint32_t state) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(ticket)) << 32) | state;
}
}  // namespace

int32_t PluginHost::concurrent_phase_begin(const slamperf_host* h, int32_t phase) {
  auto& s = self(h);
  if (s.current_frame_ < 0) {
    s.misuse("concurrent_phase_begin called outside process_once/update_outputs");
    return -1;
  }
  if (phase < 0 || static_cast<size_t>(phase) >= s.phase_names_.size()) {
    s.misuse("concurrent_phase_begin: unknown phase id");
    return -1;
  }
  for (size_t k = 0; k < kMaxOpenTickets; ++k) {
    const size_t i = (s.next_ticket_slot_ + k) % kMaxOpenTickets;
    TicketSlot& slot = s.tickets_[i];
    if ((slot.word.load(std::memory_order_relaxed) & 0xffffffffu) != Free) continue;
    slot.generation = (slot.generation + 1) % kTicketGenerations;
    const auto ticket = static_cast<int32_t>(slot.generation * kMaxOpenTickets + i);
    slot.frame = s.current_frame_;
    slot.phase = phase;
    slot.begin_ns = monotonic_ns();
    slot.word.store(ticket_word(ticket, Open), std::memory_order_release);
    s.next_ticket_slot_ = (i + 1) % kMaxOpenTickets;
    ++s.open_tickets_;
    s.phase_concurrent_[phase] = true;
    return ticket;
  }
  s.misuse("concurrent_phase_begin: too many open tickets");
  return -1;
}

void PluginHost::concurrent_phase_end(const slamperf_host* h, int32_t ticket) {
  const int64_t now = monotonic_ns();
  auto& s = self(h);
  if (ticket >= 0) {
    TicketSlot& slot = s.tickets_[static_cast<size_t>(ticket) % kMaxOpenTickets];
    uint64_t expected = ticket_word(ticket, Open);
    // A start on another thread holds the slot for a few instructions: wait for it.
    while (!slot.word.compare_exchange_weak(expected, ticket_word(ticket, Ending), std::memory_order_acquire,
                                            std::memory_order_relaxed)) {
      if (expected != ticket_word(ticket, Open) && expected != ticket_word(ticket, Starting)) break;
      expected = ticket_word(ticket, Open);
    }
    if (expected == ticket_word(ticket, Open)) {
      slot.end_ns = now;
      slot.word.store(ticket_word(ticket, Ended), std::memory_order_release);
      return;
    }
  }
  // Counted only: logging would write to the result pipe from the plugin's thread.
  s.ticket_misuse_.fetch_add(1, std::memory_order_relaxed);
}

void PluginHost::concurrent_phase_start(const slamperf_host* h, int32_t ticket) {
  const int64_t now = monotonic_ns();
  auto& s = self(h);
  if (ticket >= 0) {
    TicketSlot& slot = s.tickets_[static_cast<size_t>(ticket) % kMaxOpenTickets];
    uint64_t expected = ticket_word(ticket, Open);
    if (slot.word.compare_exchange_strong(expected, ticket_word(ticket, Starting), std::memory_order_acquire,
                                          std::memory_order_relaxed)) {
      slot.begin_ns = now;
      slot.word.store(ticket_word(ticket, Open), std::memory_order_release);
      return;
    }
  }
  s.ticket_misuse_.fetch_add(1, std::memory_order_relaxed);
}

size_t PluginHost::drain_concurrent(std::span<ConcurrentPhaseWire> out) {
  size_t n = 0;
  for (size_t i = 0; i < kMaxOpenTickets && open_tickets_ > 0 && n < out.size(); ++i) {
    TicketSlot& slot = tickets_[i];
    const uint64_t word = slot.word.load(std::memory_order_acquire);
    if ((word & 0xffffffffu) != Ended) continue;
    out[n++] = {slot.frame, slot.phase, 0, slot.end_ns - slot.begin_ns};
    slot.word.store(word & ~uint64_t{0xffffffffu}, std::memory_order_relaxed);  // Free
    --open_tickets_;
  }
  return n;
}

void PluginHost::gpu_memory(const slamperf_host* h, int64_t delta) {
  auto& s = self(h);
  int64_t now = s.gpu_live_.fetch_add(delta, std::memory_order_relaxed) + delta;
  int64_t peak = s.gpu_peak_.load(std::memory_order_relaxed);
  while (now > peak && !s.gpu_peak_.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
  }
}

const char* PluginHost::output_dir(const slamperf_host* h) { return self(h).output_dir_.c_str(); }

}  // namespace slamperf::run
