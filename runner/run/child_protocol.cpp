#include "runner/run/child_protocol.h"

#include <sys/mman.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>

#include "runner/common/error.h"

namespace slamperf::run {

const char* to_string(FrameStatus status) {
  switch (status) {
    case FrameStatus::Ok: return "ok";
    case FrameStatus::Lost: return "lost";
    case FrameStatus::Initialising: return "initialising";
    case FrameStatus::Failed: return "failed";
  }
  return "unknown";
}

const char* to_string(ChildStage stage) {
  switch (stage) {
    case ChildStage::Setup: return "measurement setup";
    case ChildStage::Configure: return "configure";
    case ChildStage::Init: return "init";
    case ChildStage::UpdateFrame: return "update_frame";
    case ChildStage::Process: return "process_once/update_outputs";
    case ChildStage::FinalCloud: return "the final update_outputs (point cloud)";
    case ChildStage::Clean: return "clean";
    case ChildStage::Done: return "exit";
  }
  return "unknown";
}

SharedChildStatus* create_shared_status() {
  void* p = mmap(nullptr, sizeof(SharedChildStatus), PROT_READ | PROT_WRITE,
                 MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw UserError(std::string("mmap of the child status page failed: ") + std::strerror(errno));
  return new (p) SharedChildStatus();
}

void destroy_shared_status(SharedChildStatus* status) {
  if (!status) return;
  status->~SharedChildStatus();
  munmap(status, sizeof(SharedChildStatus));
}

bool write_message(int fd, MessageType type, std::span<const uint8_t> payload) {
  MessageHeader header{static_cast<uint32_t>(type), static_cast<uint32_t>(payload.size())};
  iovec iov[2] = {{&header, sizeof header},
                  {const_cast<uint8_t*>(payload.data()), payload.size()}};
  size_t total = sizeof header + payload.size();
  size_t done = 0;
  while (done < total) {
    ssize_t n = writev(fd, iov, 2);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<size_t>(n);
    // Advance the iovecs past what was written (rare: only for payloads above PIPE_BUF).
    size_t skip = static_cast<size_t>(n);
    for (auto& v : iov) {
      size_t s = std::min(skip, v.iov_len);
      v.iov_base = static_cast<uint8_t*>(v.iov_base) + s;
      v.iov_len -= s;
      skip -= s;
    }
  }
  return true;
}

bool write_message(int fd, MessageType type, const std::string& payload) {
  return write_message(fd, type, std::span<const uint8_t>(
      reinterpret_cast<const uint8_t*>(payload.data()), payload.size()));
}

bool MessageReader::next(MessageType& type, std::vector<uint8_t>& payload) {
  if (buffer_.size() - offset_ < sizeof(MessageHeader)) return false;
  MessageHeader h;
  std::memcpy(&h, buffer_.data() + offset_, sizeof h);
  if (buffer_.size() - offset_ - sizeof h < h.size) return false;
  type = static_cast<MessageType>(h.type);
  const uint8_t* begin = buffer_.data() + offset_ + sizeof h;
  payload.assign(begin, begin + h.size);
  offset_ += sizeof h + h.size;
  if (offset_ > (1u << 20) && offset_ * 2 > buffer_.size()) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(offset_));
    offset_ = 0;
  }
  return true;
}

}  // namespace slamperf::run
