// Delivers the scheduled frames' payloads to the frame loop with reading, decompression and
// CRC checks done ahead: by a prefetch thread (default; a small ring of reused buffers, so no
// allocation in steady state) or all up front into memory (--preload). Runs in the child.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "runner/common/error.h"
#include "runner/dataset/container.h"
#include "runner/run/frame_schedule.h"

namespace slamperf::run {

// A scheduled frame's payload could not be read (I/O error, CRC mismatch, corrupt payload).
// `item` is its index in the schedule, so the run names the frame it failed at.
class FrameReadError : public UserError {
 public:
  FrameReadError(const std::string& message, size_t item) : UserError(message), item_(item) {}
  size_t item() const { return item_; }

 private:
  size_t item_;
};

class FrameFeeder {
 public:
  FrameFeeder(const dataset::Container& container, const FrameSchedule& schedule, bool preload);
  ~FrameFeeder();
  FrameFeeder(const FrameFeeder&) = delete;
  FrameFeeder& operator=(const FrameFeeder&) = delete;

  // Payload of schedule item `index` (called with 0, 1, 2, ... in order); valid until the next
  // call. Throws FrameReadError if the dataset could not be read (the constructor does, with
  // --preload).
  std::span<const uint8_t> get(size_t index);
  // Nanoseconds the loop spent waiting for the prefetch thread.
  int64_t wait_ns() const { return wait_ns_; }

 private:
  static constexpr size_t kSlots = 4;
  struct Slot {
    std::vector<uint8_t> scratch;
    std::span<const uint8_t> data;
  };
  void prefetch_loop();

  const dataset::Container& container_;
  const FrameSchedule& schedule_;
  bool preload_;
  std::vector<std::vector<uint8_t>> preloaded_;
  std::vector<std::span<const uint8_t>> preloaded_spans_;
  Slot slots_[kSlots];
  std::mutex mutex_;
  std::condition_variable cv_;
  size_t produced_ = 0;   // items ready
  size_t consumed_ = 0;   // items released by the consumer
  bool stop_ = false;
  bool failed_ = false;
  size_t failed_item_ = 0;
  char error_[512] = {};
  int64_t wait_ns_ = 0;
  std::thread thread_;
};

}  // namespace slamperf::run
