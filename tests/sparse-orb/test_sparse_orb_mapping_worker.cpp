// The local-mapping worker: inline with threads=1, in its own thread otherwise; a waiting job is
// replaced by a newer one, and every submitted job is ended exactly once.
#include "mapping_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <map>
#include <mutex>
#include <vector>

namespace slamperf::sparse_orb {
namespace {

struct Record {
  std::mutex mutex;
  std::vector<int> ran;                 // keyframes, in the order they ran
  std::map<int, std::vector<bool>> ended;  // ticket -> every ended() call
  std::vector<std::thread::id> threads;
};

TEST(MappingWorker, InlineRunsEachJobInTheCallersThreadAtOnce) {
  Record r;
  MappingWorker w(false, [&](int kf) { r.ran.push_back(kf); r.threads.push_back(std::this_thread::get_id()); },
                  [&](int ticket, bool ran) { r.ended[ticket].push_back(ran); });
  EXPECT_FALSE(w.concurrent());
  for (int k = 0; k < 3; ++k) {
    w.submit(k, 10 + k);
    ASSERT_EQ(r.ran.size(), static_cast<size_t>(k + 1));  // done before submit returned
  }
  EXPECT_EQ(r.ran, (std::vector<int>{0, 1, 2}));
  for (auto id : r.threads) EXPECT_EQ(id, std::this_thread::get_id());
  for (int t = 10; t < 13; ++t) EXPECT_EQ(r.ended[t], std::vector<bool>{true});
}

TEST(MappingWorker, ConcurrentReplacesAWaitingJobAndEndsEveryJobOnce) {
  Record r;
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  std::atomic<bool> first_started{false};
  {
    MappingWorker w(
        true,
        [&](int kf) {
          if (kf == 0) {
            first_started = true;
            gate.wait();  // job 0 runs until released: 1 waits, then 2 replaces it
          }
          std::lock_guard lock(r.mutex);
          r.ran.push_back(kf);
          r.threads.push_back(std::this_thread::get_id());
        },
        [&](int ticket, bool ran) {
          std::lock_guard lock(r.mutex);
          r.ended[ticket].push_back(ran);
        });
    EXPECT_TRUE(w.concurrent());
    w.submit(0, 100);
    while (!first_started) std::this_thread::yield();
    w.submit(1, 101);
    w.submit(2, 102);
    {
      std::lock_guard lock(r.mutex);
      EXPECT_EQ(r.ended[101], std::vector<bool>{false});  // dropped at once, in the submitting thread
    }
    release.set_value();
    w.wait_idle();
    std::lock_guard lock(r.mutex);
    EXPECT_EQ(r.ran, (std::vector<int>{0, 2}));
    for (auto id : r.threads) EXPECT_NE(id, std::this_thread::get_id());
    w.submit(3, 103);  // left waiting or running when the worker is destroyed
  }
  EXPECT_EQ(r.ran, (std::vector<int>{0, 2, 3}));  // the destructor finished it
  EXPECT_EQ(r.ended.size(), 4u);
  EXPECT_EQ(r.ended[100], std::vector<bool>{true});
  EXPECT_EQ(r.ended[102], std::vector<bool>{true});
  EXPECT_EQ(r.ended[103], std::vector<bool>{true});
}

}  // namespace
}  // namespace slamperf::sparse_orb
