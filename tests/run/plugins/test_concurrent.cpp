// Test plugin: concurrent phases (ABI 1.2). A "track" phase brackets each process_once; on
// every `every`-th processed frame (from 0) a piece of "mapping" work starts there and ends on
// the plugin's own thread `sleep-ms` later. mode=ok ends every piece (clean joins the thread);
// mode=leak begins tickets and never ends them (unfinished); mode=misuse, on the first frame,
// ends unknown and already ended tickets and begins more tickets than the host has;
// mode=crash raises SIGSEGV at processed frame `crash-at`. With wait=true each process_once
// first waits until the thread has ended all earlier work; with start=true the thread calls
// start() when it takes a piece of work, so time queued is not counted.
#include <slamperf/plugin.hpp>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

class Concurrent : public slamperf::Algorithm {
 public:
  explicit Concurrent(slamperf::Host host) : Algorithm(host) {
    host.declare_string("mode", "what to do with the tickets", "ok", "ok|leak|misuse|crash");
    host.declare_int("every", "start mapping work on every n-th processed frame", 3, 1, 1000);
    host.declare_int("sleep-ms", "duration of one piece of mapping work", 20, 0, 10000);
    host.declare_int("crash-at", "processed frame (from 0) of mode=crash", 7, 0, 1000000);
    host.declare_bool("wait", "wait for earlier mapping work in each process_once", false);
    host.declare_bool("start", "count mapping work from when the thread takes it", false);
  }
  ~Concurrent() override {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (worker_.joinable()) worker_.join();
  }
  bool init(std::span<const slamperf_sensor_info> sensors) override {
    primary_ = sensors[0].id;
    mode_ = host().get_string("mode");
    every_ = host().get_int("every");
    sleep_ = std::chrono::milliseconds(host().get_int("sleep-ms"));
    crash_at_ = host().get_int("crash-at");
    wait_ = host().get_bool("wait");
    start_ = host().get_bool("start");
    track_ = host().add_phase("track");
    mapping_ = host().add_phase("mapping");
    worker_ = std::thread([this] { map(); });
    return true;
  }
  bool update_frame(const slamperf_frame& frame) override { return frame.sensor_id == primary_; }
  bool process_once() override {
    slamperf::ScopedPhase phase(host(), track_);
    if (wait_) {
      std::unique_lock lock(mutex_);
      idle_.wait(lock, [this] { return jobs_.empty() && !busy_; });
    }
    if (mode_ == "crash" && count_ == crash_at_) std::raise(SIGSEGV);
    if (mode_ == "misuse" && count_ == 0) misuse();
    if (count_ % every_ == 0) {
      if (mode_ == "leak") {
        host().concurrent_phase_begin(mapping_);
      } else {
        slamperf::ConcurrentPhase work(host(), mapping_);
        std::lock_guard lock(mutex_);
        jobs_.push_back(std::move(work));
      }
      wake_.notify_one();
    }
    return true;
  }
  bool update_outputs(slamperf_outputs&) override {
    ++count_;
    return true;
  }

 private:
  void map() {
    std::unique_lock lock(mutex_);
    while (true) {
      wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // stopping, and everything queued is done
      slamperf::ConcurrentPhase work = std::move(jobs_.front());
      jobs_.pop_front();
      busy_ = true;
      lock.unlock();
      if (start_) work.start();
      std::this_thread::sleep_for(sleep_);
      work.end();
      lock.lock();
      busy_ = false;
      idle_.notify_all();
    }
  }
  void misuse() {
    host().concurrent_phase_end(123456);  // never handed out
    host().concurrent_phase_end(-1);
    const int32_t once = host().concurrent_phase_begin(mapping_);
    host().concurrent_phase_end(once);
    host().concurrent_phase_end(once);  // already ended
    std::vector<int32_t> tickets;
    for (int i = 0; i < SLAMPERF_MAX_OPEN_CONCURRENT_PHASES + 4; ++i)
      tickets.push_back(host().concurrent_phase_begin(mapping_));  // the last 4 find no room
    for (int32_t t : tickets)
      if (t >= 0) host().concurrent_phase_end(t);
    host().concurrent_phase_begin(99);  // unknown phase
  }

  uint32_t primary_ = 0;
  std::string mode_;
  long long every_ = 3, crash_at_ = 7, count_ = 0;
  std::chrono::milliseconds sleep_{20};
  bool wait_ = false, start_ = false;
  int32_t track_ = -1, mapping_ = -1;
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<slamperf::ConcurrentPhase> jobs_;
  bool busy_ = false, stop_ = false;
  std::thread worker_;
};

}  // namespace

SLAMPERF_PLUGIN(Concurrent, "test-concurrent", "1.0", "ends phase work on a thread of its own",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
