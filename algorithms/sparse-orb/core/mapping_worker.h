// The local-mapping thread: runs the expensive part of a keyframe's mapping (the local bundle
// adjustment) beside tracking, so that tracking keeps the frame rate on a 2-core board
// (`threads` 2; with 1 the tracker runs it inline and every run of a sequence is the same).
// At most one job waits: a newer keyframe's job replaces one that has not started yet, because
// its window of keyframes covers the older one's (what ORB-SLAM2 gets by interrupting its BA).
// Each job carries its concurrent phase, started when the job starts and ended when it ends,
// so the run reports the mapping time against the frame that made the keyframe.
#pragma once

#include <slamperf/plugin.hpp>

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace slamperf::sparse_orb {

class MappingWorker {
 public:
  explicit MappingWorker(std::function<void(int keyframe)> work);
  ~MappingWorker();  // finishes the running and the waiting job, then joins
  MappingWorker(const MappingWorker&) = delete;
  MappingWorker& operator=(const MappingWorker&) = delete;

  // A replaced waiting job's phase ends at once (in this thread), with no work counted.
  void submit(int keyframe, ConcurrentPhase phase);
  // Returns once no job runs or waits.
  void wait_idle();

 private:
  struct Job {
    int keyframe = -1;
    ConcurrentPhase phase;
  };
  void loop();

  std::function<void(int)> work_;
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  Job waiting_;
  bool have_waiting_ = false, busy_ = false, stop_ = false;
  std::thread thread_;
};

}  // namespace slamperf::sparse_orb
