#include "mapping_worker.h"

#include <utility>

namespace slamperf::sparse_orb {

MappingWorker::MappingWorker(std::function<void(int)> work) : work_(std::move(work)) {
  thread_ = std::thread([this] { loop(); });
}

MappingWorker::~MappingWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void MappingWorker::submit(int keyframe, ConcurrentPhase phase) {
  Job dropped;
  {
    std::lock_guard lock(mutex_);
    if (have_waiting_) dropped = std::move(waiting_);
    waiting_.keyframe = keyframe;
    waiting_.phase = std::move(phase);
    have_waiting_ = true;
  }
  wake_.notify_one();
  dropped.phase.end();
}

void MappingWorker::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !have_waiting_ && !busy_; });
}

void MappingWorker::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || have_waiting_; });
    if (!have_waiting_) return;  // stopping with nothing left to do
    Job job = std::move(waiting_);
    have_waiting_ = false;
    busy_ = true;
    lock.unlock();
    job.phase.start();
    work_(job.keyframe);
    job.phase.end();
    lock.lock();
    busy_ = false;
    if (!have_waiting_) idle_.notify_all();
  }
}

}  // namespace slamperf::sparse_orb
