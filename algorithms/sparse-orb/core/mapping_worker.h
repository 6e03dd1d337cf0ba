// Where the expensive part of a keyframe's mapping (the local bundle adjustment) runs: beside
// tracking in a thread of its own, so that tracking keeps the frame rate on a 2-core board, or
// inline in the caller's thread (`threads=1`), where every run of a sequence is the same.
// At most one job waits: a newer keyframe's job replaces one that has not started yet, because
// its window of keyframes covers the older one's (what ORB-SLAM2 gets by interrupting its BA).
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace slamperf::sparse_orb {

class MappingWorker {
 public:
  // `work(keyframe)` does the job; `ended(ticket, ran)` follows every submitted job, in the
  // thread that ran or dropped it (ran = false for a job replaced before it started).
  MappingWorker(bool concurrent, std::function<void(int keyframe)> work, std::function<void(int ticket, bool ran)> ended);
  ~MappingWorker();  // finishes the running and the waiting job, then joins
  MappingWorker(const MappingWorker&) = delete;
  MappingWorker& operator=(const MappingWorker&) = delete;

  bool concurrent() const { return concurrent_; }
  void submit(int keyframe, int ticket);
  // Returns once no job runs or waits.
  void wait_idle();

 private:
  struct Job {
    int keyframe = -1, ticket = -1;
  };
  void loop();

  const bool concurrent_;
  std::function<void(int)> work_;
  std::function<void(int, bool)> ended_;
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  Job waiting_;
  bool have_waiting_ = false, busy_ = false, stop_ = false;
  std::thread thread_;
};

}  // namespace slamperf::sparse_orb
