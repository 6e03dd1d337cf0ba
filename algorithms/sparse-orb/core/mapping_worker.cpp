#include "mapping_worker.h"

#include <utility>

namespace slamperf::sparse_orb {

MappingWorker::MappingWorker(bool concurrent, std::function<void(int)> work, std::function<void(int, bool)> ended)
    : concurrent_(concurrent), work_(std::move(work)), ended_(std::move(ended)) {
  if (concurrent_) thread_ = std::thread([this] { loop(); });
}

MappingWorker::~MappingWorker() {
  if (!concurrent_) return;
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void MappingWorker::submit(int keyframe, int ticket) {
  if (!concurrent_) {
    work_(keyframe);
    ended_(ticket, true);
    return;
  }
  Job dropped;
  bool drop = false;
  {
    std::lock_guard lock(mutex_);
    if (have_waiting_) {
      dropped = waiting_;
      drop = true;
    }
    waiting_ = {keyframe, ticket};
    have_waiting_ = true;
  }
  wake_.notify_one();
  if (drop) ended_(dropped.ticket, false);
}

void MappingWorker::wait_idle() {
  if (!concurrent_) return;
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !have_waiting_ && !busy_; });
}

void MappingWorker::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || have_waiting_; });
    if (!have_waiting_) return;  // stopping with nothing left to do
    const Job job = waiting_;
    have_waiting_ = false;
    busy_ = true;
    lock.unlock();
    work_(job.keyframe);
    ended_(job.ticket, true);
    lock.lock();
    busy_ = false;
    if (!have_waiting_) idle_.notify_all();
  }
}

}  // namespace slamperf::sparse_orb
