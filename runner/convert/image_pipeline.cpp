#include "runner/convert/image_pipeline.h"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace slamperf::convert {
namespace {

struct Slot {
  std::vector<uint8_t> pixels;  // reused across jobs: no allocation once warmed up
  std::exception_ptr error;
  bool ready = false;
};

}  // namespace

void decode_in_order(const std::vector<ImageJob>& jobs, unsigned threads, const ImageSink& sink) {
  if (jobs.empty()) return;
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<size_t>(threads, jobs.size()));
  const size_t window = 2 * static_cast<size_t>(threads);
  std::vector<Slot> slots(window);

  std::mutex mutex;
  std::condition_variable job_done, slot_freed;
  size_t next_job = 0;   // next job a worker takes
  size_t consumed = 0;   // jobs handed to the sink so far
  bool stop = false;

  auto worker = [&] {
    std::unique_lock lock(mutex);
    while (true) {
      slot_freed.wait(lock, [&] { return stop || next_job >= jobs.size() || next_job < consumed + window; });
      if (stop || next_job >= jobs.size()) return;
      const size_t index = next_job++;
      Slot& slot = slots[index % window];
      lock.unlock();
      try {
        const ImageJob& job = jobs[index];
        decode_image(job.file, job.format, job.expected, job.origin, slot.pixels);
      } catch (...) {
        slot.error = std::current_exception();
      }
      lock.lock();
      slot.ready = true;
      job_done.notify_all();
    }
  };

  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  auto shut_down = [&] {
    {
      std::lock_guard lock(mutex);
      stop = true;
    }
    slot_freed.notify_all();
    for (auto& t : pool) t.join();
  };

  try {
    for (size_t index = 0; index < jobs.size(); ++index) {
      Slot& slot = slots[index % window];
      {
        std::unique_lock lock(mutex);
        job_done.wait(lock, [&] { return slot.ready; });
      }
      if (slot.error) std::rethrow_exception(slot.error);
      sink(jobs[index], slot.pixels);  // outside the lock: workers keep decoding meanwhile
      {
        std::lock_guard lock(mutex);
        slot.ready = false;
        ++consumed;
      }
      slot_freed.notify_all();
    }
  } catch (...) {
    shut_down();
    throw;
  }
  shut_down();
}

}  // namespace slamperf::convert
