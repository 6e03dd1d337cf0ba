// The local-mapping thread: jobs run in a thread of their own, a waiting job is replaced by a
// newer one, and the destructor finishes what was submitted.
#include "mapping_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <mutex>
#include <vector>

namespace slamperf::sparse_orb {
namespace {

TEST(MappingWorker, RunsJobsInItsThreadReplacingAWaitingOneAndFinishesOnDestruction) {
  std::mutex mutex;
  std::vector<int> ran;
  std::vector<std::thread::id> threads;
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  std::atomic<bool> first_started{false};
  {
    MappingWorker w([&](int kf) {
      if (kf == 0) {
        first_started = true;
        gate.wait();  // job 0 runs until released: 1 waits, then 2 replaces it
      }
      std::lock_guard lock(mutex);
      ran.push_back(kf);
      threads.push_back(std::this_thread::get_id());
    });
    w.submit(0, {});
    while (!first_started) std::this_thread::yield();
    w.submit(1, {});
    w.submit(2, {});
    release.set_value();
    w.wait_idle();
    {
      std::lock_guard lock(mutex);
      EXPECT_EQ(ran, (std::vector<int>{0, 2}));
      for (auto id : threads) EXPECT_NE(id, std::this_thread::get_id());
    }
    w.submit(3, {});  // left waiting or running when the worker is destroyed
  }
  EXPECT_EQ(ran, (std::vector<int>{0, 2, 3}));  // the destructor finished it
}

TEST(MappingWorker, WaitIdleReturnsAtOnceWithNothingSubmitted) {
  MappingWorker w([](int) {});
  w.wait_idle();
  SUCCEED();
}

}  // namespace
}  // namespace slamperf::sparse_orb
