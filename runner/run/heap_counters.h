// Heap counters fed by the allocator interposer (heap_interpose.cpp, compiled into the
// `slamperf` executable only). Lock-free: relaxed atomics, no table of pointers (sizes come
// from malloc_usable_size). Allocations made while the calling thread is in "runner scope"
// are counted separately, so per-frame figures are the algorithm's alone.
#pragma once

#include <atomic>
#include <cstdint>

namespace slamperf::run::heap {

struct Counters {
  std::atomic<int64_t> live_bytes{0};      // algorithm (non-runner) live heap
  std::atomic<int64_t> peak_bytes{0};      // max of live_bytes since reset_peak()
  std::atomic<uint64_t> algorithm_allocations{0};
  std::atomic<uint64_t> runner_allocations{0};
};

Counters& counters();
// True when the interposer is linked into this executable (not under sanitizers, not in
// unit-test binaries); otherwise every figure is unavailable.
bool tracking_available();
void mark_tracking_available();

// Thread-local flag: allocations of a thread in runner scope are the runner's own.
bool in_runner_scope();
void set_runner_scope(bool on);

// RAII: marks the calling thread as runner (true) or algorithm (false) for its lifetime.
class Scope {
 public:
  explicit Scope(bool runner) : previous_(in_runner_scope()) { set_runner_scope(runner); }
  ~Scope() { set_runner_scope(previous_); }
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  bool previous_;
};

inline void reset_peak() {
  auto& c = counters();
  c.peak_bytes.store(c.live_bytes.load(std::memory_order_relaxed), std::memory_order_relaxed);
}

// Called by the interposer.
inline void on_alloc(int64_t bytes) {
  auto& c = counters();
  if (in_runner_scope()) {
    c.runner_allocations.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  c.algorithm_allocations.fetch_add(1, std::memory_order_relaxed);
  int64_t now = c.live_bytes.fetch_add(bytes, std::memory_order_relaxed) + bytes;
  int64_t peak = c.peak_bytes.load(std::memory_order_relaxed);
  while (now > peak &&
         !c.peak_bytes.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
  }
}
inline void on_free(int64_t bytes) {
  if (in_runner_scope()) return;
  counters().live_bytes.fetch_sub(bytes, std::memory_order_relaxed);
}

}  // namespace slamperf::run::heap
