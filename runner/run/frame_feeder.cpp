#include "runner/run/frame_feeder.h"

#include <cstdio>
#include <exception>

#include "runner/common/error.h"
#include "runner/run/heap_counters.h"
#include "runner/run/plugin_host.h"

namespace slamperf::run {
namespace {

// Touches every page so that a zero-copy (mmapped) payload is resident before the plugin sees
// it: page faults then happen here, not in the timed window.
void prefault(std::span<const uint8_t> data) {
  volatile uint8_t sink = 0;
  for (size_t i = 0; i < data.size(); i += 4096) sink = static_cast<uint8_t>(sink + data[i]);
  (void)sink;
}

}  // namespace

FrameFeeder::FrameFeeder(const dataset::Container& container, const FrameSchedule& schedule,
                         bool preload)
    : container_(container), schedule_(schedule), preload_(preload) {
  if (preload_) {
    preloaded_.resize(schedule.items.size());
    preloaded_spans_.resize(schedule.items.size());
    for (size_t i = 0; i < schedule.items.size(); ++i) {
      std::span<const uint8_t> data;
      try {
        data = container_.read(schedule.items[i].entry, preloaded_[i]);
      } catch (const UserError& e) {
        throw FrameReadError(e.what(), i);
      }
      if (data.data() != preloaded_[i].data()) preloaded_[i].assign(data.begin(), data.end());
      preloaded_spans_[i] = {preloaded_[i].data(), preloaded_[i].size()};
    }
    return;
  }
  thread_ = std::thread([this] { prefetch_loop(); });
}

FrameFeeder::~FrameFeeder() {
  if (thread_.joinable()) {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
}

void FrameFeeder::prefetch_loop() {
  heap::set_runner_scope(true);
  for (size_t i = 0; i < schedule_.items.size(); ++i) {
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || i - consumed_ < kSlots; });
      if (stop_) return;
    }
    Slot& slot = slots_[i % kSlots];
    try {
      slot.data = container_.read(schedule_.items[i].entry, slot.scratch);
      prefault(slot.data);
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      std::snprintf(error_, sizeof error_, "%s", e.what());
      failed_ = true;
      failed_item_ = i;
      cv_.notify_all();
      return;
    }
    {
      std::lock_guard lock(mutex_);
      produced_ = i + 1;
    }
    cv_.notify_all();
  }
}

std::span<const uint8_t> FrameFeeder::get(size_t index) {
  if (preload_) return preloaded_spans_[index];
  std::unique_lock lock(mutex_);
  // Item index-1 is no longer used by the caller: its slot may be refilled.
  if (index > consumed_) {
    consumed_ = index;
    cv_.notify_all();
  }
  if (produced_ <= index && !failed_) {
    int64_t t0 = monotonic_ns();
    cv_.wait(lock, [&] { return produced_ > index || failed_; });
    wait_ns_ += monotonic_ns() - t0;
  }
  if (produced_ <= index) throw FrameReadError(error_, failed_item_);
  return slots_[index % kSlots].data;
}

}  // namespace slamperf::run
