// Produce items in parallel, consume them in order: workers fill slots of a small ring
// (item k goes to slot k % ring), the calling thread consumes item 0, 1, 2, ... as each
// becomes ready. Used to render frames on every core while one thread writes the file.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace slamperf::generate {

template <typename Slot>
void run_ordered_pipeline(int count, int workers, std::vector<Slot>& slots,
                          const std::function<void(int index, Slot&)>& produce,
                          const std::function<void(int index, const Slot&)>& consume) {
  const int ring = static_cast<int>(slots.size());
  std::mutex mutex;
  std::condition_variable changed;
  int next_to_produce = 0, next_to_consume = 0;
  std::vector<int> ready(slots.size(), -1);  // index of the item a slot holds, -1 if none
  std::exception_ptr failure;

  auto worker = [&] {
    for (;;) {
      int index;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] {
          return failure || next_to_produce >= count || next_to_produce < next_to_consume + ring;
        });
        if (failure || next_to_produce >= count) return;
        index = next_to_produce++;
      }
      try {
        produce(index, slots[static_cast<size_t>(index % ring)]);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
      }
      {
        std::lock_guard lock(mutex);
        ready[static_cast<size_t>(index % ring)] = index;
      }
      changed.notify_all();
    }
  };

  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) threads.emplace_back(worker);
  try {
    for (int index = 0; index < count; ++index) {
      const auto slot = static_cast<size_t>(index % ring);
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return failure || ready[slot] == index; });
        if (failure) break;
      }
      consume(index, slots[slot]);
      {
        std::lock_guard lock(mutex);
        ready[slot] = -1;
        ++next_to_consume;
      }
      changed.notify_all();
    }
  } catch (...) {
    std::lock_guard lock(mutex);
    if (!failure) failure = std::current_exception();
  }
  changed.notify_all();
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace slamperf::generate
