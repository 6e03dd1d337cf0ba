// What an algorithm's child process tells the parent: messages on a pipe (type, size,
// payload), and a shared page with the call it is in right now, so the parent can name the
// frame of a crash or hang without any per-frame system call.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace slamperf::run {

enum class MessageType : uint32_t {
  Header = 1,  // JSON: {"phases":[..], "counters":[..], "misuse":0}
  Frame = 2,   // FrameRecordWire + int64 phases[] + int64 counters[]
  Log = 3,     // uint32 level + text
  End = 4,     // JSON: {"status","error","failure_frame","harness":{..},"reports":{..}}
  ConcurrentPhases = 5,  // ConcurrentPhaseWire[]: concurrent phase work ended since the last one
};

struct MessageHeader {
  uint32_t type;
  uint32_t size;  // payload bytes
};

// Frame record as written by the child; -1 marks an unavailable value.
struct FrameRecordWire {
  int64_t frame;
  int64_t timestamp_ns;
  int64_t begin_ns;
  int64_t end_ns;
  int64_t cpu_ns;
  int64_t thread_cpu_ns;
  int64_t heap_bytes;
  int64_t heap_peak_bytes;
  int64_t rss_bytes;
  int64_t gpu_bytes;
  uint32_t status;  // FrameStatus
  uint32_t phase_count;
  uint32_t counter_count;
  uint32_t reserved;
  double T_world_body[16];
};

// One ended piece of work of a concurrent phase (host->concurrent_phase_begin/end).
struct ConcurrentPhaseWire {
  int64_t frame;     // the frame whose processing started it (frames.csv `frame`)
  int32_t phase;     // index into the header's phases
  uint32_t reserved;
  int64_t ns;        // CLOCK_MONOTONIC time from begin to end
};

enum class FrameStatus : uint32_t { Ok = 0, Lost = 1, Initialising = 2, Failed = 3 };
const char* to_string(FrameStatus status);

enum class ChildStage : int32_t { Setup, Configure, Init, UpdateFrame, Process, FinalCloud, Clean, Done };
const char* to_string(ChildStage stage);

// In a MAP_SHARED page created before fork.
struct SharedChildStatus {
  std::atomic<int32_t> stage{0};
  std::atomic<int64_t> frame{-1};
  std::atomic<int64_t> stage_started_ns{0};
};
static_assert(std::atomic<int64_t>::is_always_lock_free);

SharedChildStatus* create_shared_status();
void destroy_shared_status(SharedChildStatus* status);

// Writes one message (header + payload) completely; false if the pipe is gone.
bool write_message(int fd, MessageType type, std::span<const uint8_t> payload);
bool write_message(int fd, MessageType type, const std::string& payload);

// Splits a byte stream into messages.
class MessageReader {
 public:
  void append(const uint8_t* data, size_t size) { buffer_.insert(buffer_.end(), data, data + size); }
  // Next complete message, if any.
  bool next(MessageType& type, std::vector<uint8_t>& payload);

 private:
  std::vector<uint8_t> buffer_;
  size_t offset_ = 0;
};

}  // namespace slamperf::run
