// kfusion-cpp's work sharing (cpu/run_split.h): every index of the range taken exactly once,
// whatever the team, the chunk and the range; each thread's first takes are the front of its
// own run; a thread whose run is done takes from the back of the fullest run.
#include "run_split.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <utility>
#include <vector>

namespace slamperf::kfusion {
namespace {

// How often each index of [begin, end) was handed out, with `team` OpenMP threads drawing from
// a split made for `runs` threads.
std::vector<int> takes(int begin, int end, int runs, int team, int chunk) {
  std::vector<std::atomic<int>> count(static_cast<size_t>(std::max(end - begin, 0)) + 2);
  RunSplit split(begin, end, runs, chunk);
#pragma omp parallel num_threads(team)
  {
    const int me = omp_get_thread_num();
    for (int first, last; split.next(me, first, last);) {
      EXPECT_LT(first, last);
      EXPECT_LE(last - first, chunk);
      for (int i = first; i < last; ++i) {
        // Out of range lands in the two guard slots, which must stay 0.
        const int slot = i < begin ? end - begin : i >= end ? end - begin + 1 : i - begin;
        count[static_cast<size_t>(slot)].fetch_add(1, std::memory_order_relaxed);
      }
    }
  }
  std::vector<int> out;
  for (const auto& c : count) out.push_back(c.load());
  return out;
}

TEST(RunSplit, EveryIndexExactlyOnce) {
  for (int team : {1, 2, 3, 8})
    for (int runs : {1, 2, 5, 8})
      for (int chunk : {1, 4, 7})
        for (auto [begin, end] : {std::pair{0, 240}, {7, 8}, {3, 3}, {10, 13}, {-5, 1000}}) {
          const std::vector<int> count = takes(begin, end, runs, team, chunk);
          const size_t n = static_cast<size_t>(end - begin);
          for (size_t i = 0; i < n; ++i)
            ASSERT_EQ(count[i], 1) << "index " << begin + static_cast<int>(i) << " team " << team << " runs " << runs
                                   << " chunk " << chunk;
          EXPECT_EQ(count[n], 0);
          EXPECT_EQ(count[n + 1], 0);
        }
}

TEST(RunSplit, ManyThreadsSmallChunksUnderContention) {
  const std::vector<int> count = takes(0, 20000, 8, 8, 1);
  for (size_t i = 0; i < 20000; ++i) ASSERT_EQ(count[i], 1) << "index " << i;
}

// The next chunk thread `me` takes, as [first, last), or {-1, -1} when the range is done.
std::pair<int, int> take(RunSplit& split, int me) {
  int first = -1, last = -1;
  if (!split.next(me, first, last)) return {-1, -1};
  return {first, last};
}

TEST(RunSplit, OwnRunFrontToBackThenTheFullestRunsBack) {
  // Four runs of 10 over [0, 40), chunks of 3, drawn from one thread in turn as thread 1.
  RunSplit split(0, 40, 4, 3);
  EXPECT_EQ(take(split, 1), (std::pair{10, 13}));
  EXPECT_EQ(take(split, 1), (std::pair{13, 16}));
  EXPECT_EQ(take(split, 1), (std::pair{16, 19}));
  EXPECT_EQ(take(split, 1), (std::pair{19, 20}));
  // Run 1 is done: the back of run 0 (the first of the equally full runs).
  EXPECT_EQ(take(split, 1), (std::pair{7, 10}));
  // Run 0 now has 7 left, runs 2 and 3 have 10: run 2's back next.
  EXPECT_EQ(take(split, 1), (std::pair{27, 30}));
  // Thread 0 still starts at the front of its own run.
  EXPECT_EQ(take(split, 0), (std::pair{0, 3}));
}

TEST(RunSplit, ATeamLargerThanTheRunsShares) {
  // Thread ids past the runs have no run of their own and only take from the others' backs,
  // until nothing is left.
  RunSplit split(0, 6, 2, 2);
  EXPECT_EQ(take(split, 5), (std::pair{1, 3}));
  EXPECT_EQ(take(split, 5), (std::pair{4, 6}));
  EXPECT_EQ(take(split, 5), (std::pair{0, 1}));
  EXPECT_EQ(take(split, 5), (std::pair{3, 4}));
  EXPECT_EQ(take(split, 5), (std::pair{-1, -1}));
}

TEST(RunSplit, AChunkBelowOneTakesOne) {
  RunSplit split(0, 2, 1, 0);
  EXPECT_EQ(take(split, 0), (std::pair{0, 1}));
  EXPECT_EQ(take(split, 0), (std::pair{1, 2}));
  EXPECT_EQ(take(split, 0), (std::pair{-1, -1}));
}

TEST(RunSplit, ForEachSplitSerialAndParallelCoverTheRange) {
  for (bool parallel : {false, true}) {
    std::vector<std::atomic<int>> count(100);
    for_each_split(0, 100, 6, parallel, [&](int i) { count[static_cast<size_t>(i)].fetch_add(1); });
    for (size_t i = 0; i < count.size(); ++i)
      ASSERT_EQ(count[i].load(), 1) << "index " << i << " parallel " << parallel;
  }
  std::vector<int> order;
  for_each_split(3, 9, 2, false, [&](int i) { order.push_back(i); });
  EXPECT_EQ(order, (std::vector<int>{3, 4, 5, 6, 7, 8}));
}

}  // namespace
}  // namespace slamperf::kfusion
