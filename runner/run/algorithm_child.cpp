#include "runner/run/algorithm_child.h"

#include <fcntl.h>
#include <limits.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>

#include <nlohmann/json.hpp>

#include "runner/run/final_cloud.h"
#include "runner/run/frame_feeder.h"
#include "runner/run/heap_counters.h"
#include "runner/run/parent_death.h"
#include "runner/run/plugin_host.h"

namespace slamperf::run {
namespace {

int64_t clock_ns(clockid_t clock) {
  timespec ts;
  clock_gettime(clock, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

// Resident set size from a held-open /proc/self/statm (pread at 0 regenerates it).
class RssReader {
 public:
  RssReader() : fd_(open("/proc/self/statm", O_RDONLY | O_CLOEXEC)), page_(sysconf(_SC_PAGESIZE)) {}
  ~RssReader() {
    if (fd_ >= 0) close(fd_);
  }
  int64_t bytes() const {
    if (fd_ < 0) return -1;
    char buf[128];
    ssize_t n = pread(fd_, buf, sizeof buf - 1, 0);
    if (n <= 0) return -1;
    buf[n] = 0;
    const char* p = std::strchr(buf, ' ');
    if (!p) return -1;
    return std::strtoll(p + 1, nullptr, 10) * page_;
  }

 private:
  int fd_;
  int64_t page_;
};

// Processed frames before the runner's allocation count is expected to stay flat.
constexpr int64_t kWarmupFrames = 5;

class ChildRun {
 public:
  ChildRun(const AlgorithmSpec& spec, const dataset::Container& container, const LoopOptions& options,
           std::span<Measurement* const> measurements, const std::filesystem::path& output_dir,
           int fd, SharedChildStatus* status)
      : spec_(spec), container_(container), options_(options), measurements_(measurements),
        fd_(fd), status_(status), params_(spec.params),
        host_(params_, true, output_dir.string(),
              [this](uint32_t level, const char* message) { send_log(level, message); }),
        cloud_file_(estimated_cloud_file(output_dir, spec.alias)), concurrent_(PluginHost::kMaxOpenTickets) {}

  int run() {
    nlohmann::json end = {{"status", "ok"}, {"error", nullptr}, {"failure_frame", nullptr}};
    void* instance = nullptr;
    const auto& d = spec_.library->descriptor();
    std::error_code ignored;
    std::filesystem::remove(cloud_file_, ignored);  // an earlier run's cloud must not pass for this one's
    try {
      enter(ChildStage::Setup, -1);
      for (auto* m : measurements_) m->child_setup(spec_.alias);
      for (auto* m : measurements_) {
        counter_offsets_.push_back(counter_names_.size());
        for (auto& c : m->frame_columns()) counter_names_.push_back(c);
      }
      counter_offsets_.push_back(counter_names_.size());

      enter(ChildStage::Configure, -1);
      host_.set_stage(PluginHost::Stage::Configure);
      {
        heap::Scope algorithm(false);
        instance = d.configure(host_.raw());
      }
      if (!instance) return finish(end, "failed", "configure returned NULL", std::nullopt, nullptr);

      enter(ChildStage::Init, -1);
      host_.set_stage(PluginHost::Stage::Init);
      bool ok;
      {
        heap::Scope algorithm(false);
        ok = d.init(instance, spec_.sensors.infos.data(), static_cast<uint32_t>(spec_.sensors.infos.size()));
      }
      host_.set_stage(PluginHost::Stage::Running);
      if (!ok) return finish(end, "failed", "init returned false", std::nullopt, instance);

      nlohmann::json header = {{"phases", host_.phase_names()}, {"counters", counter_names_}};
      send(MessageType::Header, header.dump());
      loop(instance, end);
      // Only a cloud that can be scored is worth extracting (a whole volume, for a TSDF).
      if (end["status"] == "ok" && processed_frames_ > 0 &&
          container_.find_sensor(dataset::SensorType::GtPointCloud)) {
        enter(ChildStage::FinalCloud, -1);
        const FinalCloud cloud = save_final_cloud(d, instance, cloud_file_);
        if (!cloud.error.empty()) send_log(SLAMPERF_LOG_WARNING, ("no point cloud: " + cloud.error).c_str());
      }
    } catch (const FrameReadError& e) {
      // Reading happens ahead of the plugin calls, so the shared status still names the frame
      // before the one that could not be read.
      return finish(end, "failed", e.what(), spec_.schedule.items[e.item()].frame, instance);
    } catch (const std::exception& e) {
      return finish(end, "failed", e.what(), status_->frame.load() >= 0
                                                 ? std::optional<int64_t>(status_->frame.load())
                                                 : std::nullopt, instance);
    }
    return finish(end, end["status"].get<std::string>(), std::nullopt, std::nullopt, instance);
  }

 private:
  void enter(ChildStage stage, int64_t frame) {
    status_->frame.store(frame, std::memory_order_relaxed);
    status_->stage_started_ns.store(monotonic_ns(), std::memory_order_relaxed);
    status_->stage.store(static_cast<int32_t>(stage), std::memory_order_release);
  }

  // A broken result pipe means the runner is gone: nobody would read another record, so stop
  // at once instead of computing on (or hanging in a plugin call) as an orphan.
  void send(MessageType type, std::span<const uint8_t> payload) {
    if (!write_message(fd_, type, payload)) _exit(kParentGoneExitStatus);
  }
  void send(MessageType type, const std::string& payload) {
    send(type, std::span(reinterpret_cast<const uint8_t*>(payload.data()), payload.size()));
  }

  void send_log(uint32_t level, const char* message) {
    uint8_t buf[4 + 2000];
    size_t len = std::min<size_t>(std::strlen(message), sizeof buf - 4);
    std::memcpy(buf, &level, 4);
    std::memcpy(buf + 4, message, len);
    send(MessageType::Log, std::span<const uint8_t>(buf, 4 + len));
  }

  // Concurrent phase work that ended since the last call. Each message stays within PIPE_BUF,
  // so it is written whole even while a plugin thread logs.
  void send_concurrent() {
    constexpr size_t kPerMessage = (PIPE_BUF - sizeof(MessageHeader)) / sizeof(ConcurrentPhaseWire);
    const size_t n = host_.drain_concurrent(concurrent_);
    for (size_t i = 0; i < n; i += kPerMessage)
      send(MessageType::ConcurrentPhases,
           std::span(reinterpret_cast<const uint8_t*>(concurrent_.data() + i),
                     std::min(kPerMessage, n - i) * sizeof(ConcurrentPhaseWire)));
  }

  void loop(void* instance, nlohmann::json& end) {
    const auto& d = spec_.library->descriptor();
    const auto& items = spec_.schedule.items;
    FrameFeeder feeder(container_, spec_.schedule, options_.preload);
    RssReader rss;
    const size_t phases = host_.phase_names().size();
    const size_t counters = counter_names_.size();
    std::vector<uint8_t> record(sizeof(FrameRecordWire) + 8 * (phases + counters));
    std::vector<int64_t> counter_values(counters);
    const bool heap_on = heap::tracking_available();
    auto& hc = heap::counters();

    int64_t plugin_ns = 0, sleep_ns = 0, processed = 0, skipped = 0;
    uint64_t runner_allocs_after_first = 0, algorithm_allocs_after_first = 0;
    const int64_t loop_start = monotonic_ns();
    const int64_t ts0 = items.empty() ? 0 : items.front().timestamp_ns;

    for (size_t i = 0; i < items.size(); ++i) {
      const Delivery& item = items[i];
      std::span<const uint8_t> data = feeder.get(i);
      if (options_.realtime) {
        // Dataset time runs with wall time from the first frame: wait when early, drop a frame
        // whose successor of the same sensor is already due (SLAMBench's RealTimeFrameStream).
        int64_t now = monotonic_ns();
        int64_t due = loop_start + (item.timestamp_ns - ts0);
        if (item.next_same_sensor_ns != INT64_MAX && now >= loop_start + (item.next_same_sensor_ns - ts0)) {
          skipped += item.primary ? 1 : 0;
          continue;
        }
        if (now < due) {
          timespec ts{static_cast<time_t>(due / 1000000000), static_cast<long>(due % 1000000000)};
          clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
          sleep_ns += monotonic_ns() - now;
        }
      }
      const dataset::FrameEntry& entry = container_.frame(item.entry);
      const dataset::SensorDesc& sensor = container_.sensors()[item.sensor_id];
      slamperf_frame frame{};
      frame.struct_size = sizeof frame;
      frame.sensor_id = item.sensor_id;
      frame.timestamp_ns = entry.timestamp_ns;
      frame.data = data.data();
      frame.size_bytes = data.size();
      frame.width = sensor.camera.width;
      frame.height = sensor.camera.height;
      frame.stride_bytes = sensor.camera.width * dataset::bytes_per_pixel(sensor.camera.pixel_format);
      frame.pixel_format = static_cast<uint32_t>(sensor.camera.pixel_format);

      enter(ChildStage::UpdateFrame, item.frame);
      bool ready;
      int64_t u0 = monotonic_ns();
      {
        heap::Scope algorithm(false);
        ready = d.update_frame(instance, &frame);
      }
      plugin_ns += monotonic_ns() - u0;
      if (!ready) continue;

      enter(ChildStage::Process, item.frame);
      slamperf_outputs out{};
      out.struct_size = sizeof out;
      out.timestamp_ns = entry.timestamp_ns;
      for (int k = 0; k < 4; ++k) out.T_world_body[k * 5] = 1.0;
      host_.begin_frame(item.frame);
      heap::reset_peak();
      for (auto* m : measurements_) m->child_frame_begin();

      // ---- timed window: process_once + update_outputs of this algorithm only ----
      const int64_t cpu0 = clock_ns(CLOCK_PROCESS_CPUTIME_ID);
      const int64_t tcpu0 = clock_ns(CLOCK_THREAD_CPUTIME_ID);
      const int64_t t0 = monotonic_ns();
      bool ok;
      {
        heap::Scope algorithm(false);
        ok = d.process_once(instance) && d.update_outputs(instance, &out);
      }
      const int64_t t1 = monotonic_ns();
      const int64_t tcpu1 = clock_ns(CLOCK_THREAD_CPUTIME_ID);
      const int64_t cpu1 = clock_ns(CLOCK_PROCESS_CPUTIME_ID);
      // ---- end of the timed window ----
      host_.end_frame();
      for (auto& v : counter_values) v = -1;
      for (size_t m = 0; m < measurements_.size(); ++m)
        measurements_[m]->child_frame_end(std::span<int64_t>(counter_values.data() + counter_offsets_[m],
                                                             counter_offsets_[m + 1] - counter_offsets_[m]));
      plugin_ns += t1 - t0;

      FrameRecordWire r{};
      r.frame = item.frame;
      r.timestamp_ns = out.timestamp_ns;
      r.begin_ns = t0;
      r.end_ns = t1;
      r.cpu_ns = cpu1 - cpu0;
      r.thread_cpu_ns = tcpu1 - tcpu0;
      r.heap_bytes = heap_on ? hc.live_bytes.load(std::memory_order_relaxed) : -1;
      r.heap_peak_bytes = heap_on ? hc.peak_bytes.load(std::memory_order_relaxed) : -1;
      r.rss_bytes = rss.bytes();
      r.gpu_bytes = host_.gpu_peak_bytes();
      r.status = !ok ? static_cast<uint32_t>(FrameStatus::Failed)
                     : out.tracking_status <= 2 ? out.tracking_status
                                                : static_cast<uint32_t>(FrameStatus::Lost);
      r.phase_count = static_cast<uint32_t>(phases);
      r.counter_count = static_cast<uint32_t>(counters);
      std::memcpy(r.T_world_body, out.T_world_body, sizeof r.T_world_body);
      std::memcpy(record.data(), &r, sizeof r);
      uint8_t* tail = record.data() + sizeof r;
      for (size_t p = 0; p < phases; ++p) {
        int64_t ns = host_.phase_ns(p);
        std::memcpy(tail + 8 * p, &ns, 8);
      }
      if (counters) std::memcpy(tail + 8 * phases, counter_values.data(), 8 * counters);  // data() may be null
      send(MessageType::Frame, record);
      send_concurrent();
      // Steady state starts once the prefetch ring's buffers have been sized.
      if (++processed == kWarmupFrames) {
        runner_allocs_after_first = hc.runner_allocations.load(std::memory_order_relaxed);
        algorithm_allocs_after_first = hc.algorithm_allocations.load(std::memory_order_relaxed);
      }
      if (!ok) {
        end["status"] = "failed";
        end["error"] = "process_once or update_outputs returned false";
        end["failure_frame"] = item.frame;
        break;
      }
    }
    const int64_t loop_ns = monotonic_ns() - loop_start;
    processed_frames_ = processed;
    // Snapshot before building the report below, whose JSON allocations are not the loop's.
    const uint64_t runner_allocs_end = hc.runner_allocations.load(std::memory_order_relaxed);
    const uint64_t algorithm_allocs_end = hc.algorithm_allocations.load(std::memory_order_relaxed);
    const int64_t outside = loop_ns - plugin_ns - feeder.wait_ns() - sleep_ns;
    end["frames_skipped"] = skipped;
    end["harness"] = {
        {"loop_wall_s", loop_ns / 1e9},
        {"plugin_s", plugin_ns / 1e9},
        {"waiting_for_frames_s", feeder.wait_ns() / 1e9},
        {"realtime_sleep_s", sleep_ns / 1e9},
        {"outside_plugin_us_per_frame", processed ? outside / 1e3 / static_cast<double>(processed) : 0.0},
        {"runner_allocations_steady_state",
         heap_on && processed >= kWarmupFrames ? nlohmann::json(runner_allocs_end - runner_allocs_after_first)
                                               : nlohmann::json(nullptr)},
        // The algorithm's own (all its threads), per frame after the same warm-up: what a
        // plugin allocates in its steady state.
        {"algorithm_allocations_per_frame",
         heap_on && processed > kWarmupFrames
             ? nlohmann::json(static_cast<double>(algorithm_allocs_end - algorithm_allocs_after_first) /
                              static_cast<double>(processed - kWarmupFrames))
             : nlohmann::json(nullptr)}};
  }

  int finish(nlohmann::json& end, const std::string& status, std::optional<std::string> error,
             std::optional<int64_t> failure_frame, void* instance) {
    end["status"] = status;
    if (error) end["error"] = *error;
    if (failure_frame) end["failure_frame"] = *failure_frame;
    if (instance) {
      enter(ChildStage::Clean, -1);
      heap::Scope algorithm(false);
      spec_.library->descriptor().clean(instance);
    }
    // Work that ended on the plugin's threads up to clean (which should have joined them).
    send_concurrent();
    if (const uint64_t bad = host_.concurrent_ticket_misuse_count())
      send_log(SLAMPERF_LOG_PLUGIN_MISBEHAVING,
               ("concurrent_phase_end/start: " + std::to_string(bad) + " call(s) with an unknown or already ended ticket").c_str());
    nlohmann::json concurrent = nlohmann::json::array();
    for (size_t p = 0; p < host_.phase_names().size(); ++p)
      if (host_.ran_concurrently(p)) concurrent.push_back(host_.phase_names()[p]);
    end["concurrent_phases"] = {{"phases", concurrent}, {"unfinished", host_.open_tickets()}};
    enter(ChildStage::Done, -1);
    nlohmann::json reports = nlohmann::json::object();
    for (auto* m : measurements_) {
      try {
        reports[m->name()] = m->child_report();
      } catch (const std::exception& e) {
        reports[m->name()] = {{"error", e.what()}};
      }
    }
    end["reports"] = reports;
    end["misuse_count"] = host_.misuse_count();
    end["heap_end_bytes"] = heap::tracking_available() ? nlohmann::json(heap::counters().live_bytes.load()) : nlohmann::json(nullptr);
    send(MessageType::End, end.dump());
    return 0;
  }

  const AlgorithmSpec& spec_;
  const dataset::Container& container_;
  const LoopOptions& options_;
  std::span<Measurement* const> measurements_;
  int fd_;
  SharedChildStatus* status_;
  ParamStore params_;
  PluginHost host_;
  std::vector<std::string> counter_names_;
  std::vector<size_t> counter_offsets_;
  std::filesystem::path cloud_file_;
  int64_t processed_frames_ = 0;
  std::vector<ConcurrentPhaseWire> concurrent_;
};

}  // namespace

void run_algorithm_child(const AlgorithmSpec& spec, const dataset::Container& container,
                         const LoopOptions& options, std::span<Measurement* const> measurements,
                         const std::filesystem::path& output_dir, int fd, SharedChildStatus* status) {
  heap::set_runner_scope(true);
  auto& hc = heap::counters();
  hc.live_bytes.store(0);
  hc.peak_bytes.store(0);
  hc.algorithm_allocations.store(0);
  hc.runner_allocations.store(0);
  int code = 1;
  try {
    ChildRun run(spec, container, options, measurements, output_dir, fd, status);
    code = run.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slamperf run: child of '%s': %s\n", spec.alias.c_str(), e.what());
  }
  std::fflush(nullptr);
  // _exit: no static destructors or atexit handlers of the parent's libraries in the child.
  _exit(code);
}

}  // namespace slamperf::run
