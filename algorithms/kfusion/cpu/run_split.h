// Work sharing for kfusion-cpp's parallel loops over rows (or slices): each thread of the team
// works through its own contiguous run of the range, front to back, and a thread whose run is
// done takes chunks from the back of the run that has the most left. So a thread's rows are
// neighbours (the raycast's next row samples the voxels its last one brought into the core's
// cache; a dynamic schedule in bands of 16 rows dealt the bands out alternately) and the threads
// finish within a chunk of each other whatever the rows cost (a guided schedule, whose first
// chunks are half the range, balances only rows of about equal cost).
#pragma once

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstdint>

namespace slamperf::kfusion {

class RunSplit {
 public:
  static constexpr int kMaxRuns = 64;

  // [begin, end) in one run per thread of a team of `threads`, taken `chunk` (at least 1) at a
  // time. Called before the parallel region; a team smaller than `threads` still covers the
  // whole range (the runs without a thread are taken from by the others).
  RunSplit(int begin, int end, int threads, int chunk)
      : runs_(std::clamp(threads, 1, kMaxRuns)), chunk_(std::max(chunk, 1)) {
    const int64_t n = std::max(end - begin, 0);
    for (int r = 0; r < runs_; ++r)
      run_[r].bounds.store(pack(begin + static_cast<int>(n * r / runs_), begin + static_cast<int>(n * (r + 1) / runs_)),
                           std::memory_order_relaxed);
  }

  // The next chunk [first, last) for thread `me` of the team; false when the range is done.
  bool next(int me, int& first, int& last) {
    if (me < runs_ && take_front(run_[me].bounds, first, last)) return true;
    for (;;) {  // own run done: the back of the run with the most left
      int best = -1;
      int64_t most = 0;
      for (int r = 0; r < runs_; ++r) {
        const uint64_t b = run_[r].bounds.load(std::memory_order_relaxed);
        if (const int64_t left = int64_t{hi(b)} - lo(b); left > most) {
          most = left;
          best = r;
        }
      }
      if (best < 0) return false;
      if (take_back(run_[best].bounds, first, last)) return true;
    }
  }

 private:
  static uint64_t pack(int front, int back) {
    return static_cast<uint64_t>(static_cast<uint32_t>(front)) |
           static_cast<uint64_t>(static_cast<uint32_t>(back)) << 32;
  }
  static int lo(uint64_t b) { return static_cast<int>(static_cast<uint32_t>(b)); }
  static int hi(uint64_t b) { return static_cast<int>(static_cast<uint32_t>(b >> 32)); }

  bool take_front(std::atomic<uint64_t>& bounds, int& first, int& last) const {
    uint64_t b = bounds.load(std::memory_order_relaxed);
    for (;;) {
      if (lo(b) >= hi(b)) return false;
      const int f = lo(b), l = std::min(hi(b), f + chunk_);
      if (bounds.compare_exchange_weak(b, pack(l, hi(b)), std::memory_order_relaxed)) {
        first = f;
        last = l;
        return true;
      }
    }
  }
  bool take_back(std::atomic<uint64_t>& bounds, int& first, int& last) const {
    uint64_t b = bounds.load(std::memory_order_relaxed);
    for (;;) {
      if (lo(b) >= hi(b)) return false;
      const int l = hi(b), f = std::max(lo(b), l - chunk_);
      if (bounds.compare_exchange_weak(b, pack(lo(b), f), std::memory_order_relaxed)) {
        first = f;
        last = l;
        return true;
      }
    }
  }

  struct alignas(64) Run {  // a cache line each: the threads' front takes do not contend
    std::atomic<uint64_t> bounds{0};  // front in the low half, back in the high half
  };
  Run run_[kMaxRuns];
  int runs_, chunk_;
};

// body(i) for i in [begin, end), on the OpenMP team in RunSplit's runs of `chunk` where
// `parallel`, else in order on the calling thread.
template <class Body>
void for_each_split(int begin, int end, int chunk, bool parallel, const Body& body) {
  if (!parallel) {
    for (int i = begin; i < end; ++i) body(i);
    return;
  }
  RunSplit split(begin, end, omp_get_max_threads(), chunk);
#pragma omp parallel
  {
    const int me = omp_get_thread_num();
    for (int first, last; split.next(me, first, last);)
      for (int i = first; i < last; ++i) body(i);
  }
}

}  // namespace slamperf::kfusion
