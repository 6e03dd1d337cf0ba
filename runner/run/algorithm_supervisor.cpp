#include "runner/run/algorithm_supervisor.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "runner/common/error.h"
#include "runner/run/algorithm_child.h"
#include "runner/run/parent_death.h"
#include "runner/run/plugin_host.h"
#include "runner/run/run_interrupt.h"

namespace slamperf::run {
namespace {

const char* level_name(uint32_t level) {
  switch (level) {
    case SLAMPERF_LOG_DEBUG: return "debug";
    case SLAMPERF_LOG_INFO: return "info";
    case SLAMPERF_LOG_WARNING: return "warning";
    case SLAMPERF_LOG_ERROR: return "error";
    case SLAMPERF_LOG_PLUGIN_MISBEHAVING: return "plugin-misbehaving";
  }
  return "unknown";
}

class Collector {
 public:
  Collector(const AlgorithmSpec& spec, AlgorithmResult& result, ResultsWriter& writer)
      : spec_(spec), result_(result), writer_(writer) {}

  void handle(MessageType type, const std::vector<uint8_t>& payload) {
    switch (type) {
      case MessageType::Header: {
        auto j = nlohmann::json::parse(payload.begin(), payload.end());
        result_.phases = j["phases"].get<std::vector<std::string>>();
        counters_ = j["counters"].get<std::vector<std::string>>();
        writer_.begin_algorithm(spec_.alias, result_.phases, counters_, spec_.schedule.primary_in_window);
        began_ = true;
        break;
      }
      case MessageType::Frame: {
        if (payload.size() < sizeof(FrameRecordWire)) break;
        FrameRecordWire r;
        std::memcpy(&r, payload.data(), sizeof r);
        size_t n = r.phase_count + r.counter_count;
        if (payload.size() != sizeof r + 8 * n) break;
        values_.resize(n);
        std::memcpy(values_.data(), payload.data() + sizeof r, 8 * n);
        writer_.frame(r, {values_.data(), r.phase_count}, {values_.data() + r.phase_count, r.counter_count});
        result_.add_frame(r, values_.data());
        last_frame_ = r.frame;
        break;
      }
      case MessageType::Log: {
        if (payload.size() < 4) break;
        uint32_t level;
        std::memcpy(&level, payload.data(), 4);
        std::string text(payload.begin() + 4, payload.end());
        if (result_.log.size() < 100) result_.log.push_back({{"level", level_name(level)}, {"message", text}});
        last_error_log_ = level >= SLAMPERF_LOG_ERROR ? text : last_error_log_;
        break;
      }
      case MessageType::ConcurrentPhases: {
        if (payload.size() % sizeof(ConcurrentPhaseWire) != 0) break;
        for (size_t off = 0; off < payload.size(); off += sizeof(ConcurrentPhaseWire)) {
          ConcurrentPhaseWire w;
          std::memcpy(&w, payload.data() + off, sizeof w);
          if (w.phase < 0 || static_cast<size_t>(w.phase) >= result_.phases.size()) continue;
          writer_.concurrent(w, result_.phases[static_cast<size_t>(w.phase)]);
          result_.add_concurrent(w);
        }
        break;
      }
      case MessageType::End: {
        end_ = nlohmann::json::parse(payload.begin(), payload.end());
        break;
      }
    }
  }
  bool began() const { return began_; }
  const nlohmann::json& end() const { return end_; }
  const std::string& last_error_log() const { return last_error_log_; }

 private:
  const AlgorithmSpec& spec_;
  AlgorithmResult& result_;
  ResultsWriter& writer_;
  std::vector<std::string> counters_;
  std::vector<int64_t> values_;
  bool began_ = false;
  int64_t last_frame_ = -1;
  nlohmann::json end_;
  std::string last_error_log_;
};

std::string where(const SharedChildStatus& s) {
  auto stage = static_cast<ChildStage>(s.stage.load());
  std::string w = std::string("in ") + to_string(stage);
  int64_t f = s.frame.load();
  if (f >= 0) w += " of frame " + std::to_string(f);
  return w;
}

}  // namespace

AlgorithmResult run_isolated(const AlgorithmSpec& spec, const dataset::Container& container,
                             const LoopOptions& options, std::span<Measurement* const> measurements,
                             const std::filesystem::path& output_dir, ResultsWriter& writer) {
  AlgorithmResult result;
  SharedChildStatus* status = create_shared_status();
  status->stage_started_ns.store(monotonic_ns());  // the timeout clock starts at fork
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw UserError(std::string("pipe failed: ") + std::strerror(errno));
  std::fflush(nullptr);  // nothing buffered may be written twice
  const pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) throw UserError(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    end_with_parent(parent);
    close(fds[0]);
    reset_interrupt_handlers_in_child();
    run_algorithm_child(spec, container, options, measurements, output_dir, fds[1], status);
  }
  close(fds[1]);

  Collector collector(spec, result, writer);
  MessageReader reader;
  std::vector<uint8_t> payload;
  uint8_t buf[65536];
  // At least 1 ns: a tiny positive --frame-timeout must not round to 0 (= never).
  const int64_t timeout_ns =
      options.frame_timeout_s > 0 ? std::max<int64_t>(1, static_cast<int64_t>(options.frame_timeout_s * 1e9)) : 0;
  bool timed_out = false;
  std::string timeout_where;
  int64_t timeout_frame = -1;
  int stop_signal = 0;           // the run was asked to stop (run_interrupt.h)
  int64_t stop_sent_ns = 0;
  std::string stop_where;
  while (true) {
    // After a write fault nothing more can be recorded (run_session.cpp marks the algorithm
    // failed with the fault), so the plugin is stopped like an interrupted one, not left computing.
    const int sig = interrupt_signal();
    if (stop_signal == 0 && (sig != 0 || !writer.error().empty())) {
      stop_signal = sig != 0 ? sig : SIGTERM;
      stop_where = where(*status);
      stop_sent_ns = monotonic_ns();
      kill(pid, SIGTERM);
    } else if (stop_signal != 0 && monotonic_ns() - stop_sent_ns > 2'000'000'000) {
      kill(pid, SIGKILL);  // a plugin that blocks SIGTERM
    }
    pollfd p{fds[0], POLLIN, 0};
    int rc = poll(&p, 1, 100);
    if (rc < 0 && errno != EINTR) break;
    if (rc > 0) {
      ssize_t n = read(fds[0], buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;  // EOF: the child exited or died
      reader.append(buf, static_cast<size_t>(n));
      MessageType type;
      while (reader.next(type, payload)) collector.handle(type, payload);
      continue;
    }
    if (timeout_ns > 0 && !timed_out && static_cast<ChildStage>(status->stage.load()) != ChildStage::Done &&
        monotonic_ns() - status->stage_started_ns.load() > timeout_ns) {
      timed_out = true;
      timeout_where = where(*status);
      timeout_frame = status->frame.load();
      kill(pid, SIGKILL);
    }
  }
  close(fds[0]);
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  const auto& end = collector.end();
  // A stop signal sent to the whole process group (kill -TERM -<pgid>; a plugin that restored
  // SIGINT) can end the child before the loop above saw the runner's flag. The kernel queues a
  // group's signal to every member before any of them can be reaped, so the flag is set by now.
  if (stop_signal == 0 && end.is_null() && WIFSIGNALED(wstatus) && is_stop_signal(WTERMSIG(wstatus)) &&
      interrupt_signal() != 0) {
    stop_signal = interrupt_signal();
    stop_where = where(*status);
  }
  if (stop_signal != 0 && end.is_null()) {
    result.status = "interrupted";
    result.error = "stopped by " + signal_name(stop_signal) + " " + stop_where +
                   " (the frames measured before are kept)";
    if (status->frame.load() >= 0) result.failure_frame = status->frame.load();
  } else if (timed_out) {
    result.status = "timeout";
    char secs[32];
    std::snprintf(secs, sizeof secs, "%g", options.frame_timeout_s);
    result.error = std::string("no progress for ") + secs + " s " + timeout_where + " (--frame-timeout); killed";
    if (timeout_frame >= 0) result.failure_frame = timeout_frame;
  } else if (WIFSIGNALED(wstatus)) {
    int sig = WTERMSIG(wstatus);
    result.status = "crashed";
    result.error = "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ") " + where(*status);
    if (status->frame.load() >= 0) result.failure_frame = status->frame.load();
  } else if (end.is_null()) {
    result.status = "failed";
    result.error = "child exited with status " + std::to_string(WEXITSTATUS(wstatus)) + " " +
                   where(*status) + " without reporting";
    if (status->frame.load() >= 0) result.failure_frame = status->frame.load();
  } else {
    result.status = end.value("status", "failed");
    if (end.contains("error") && !end["error"].is_null()) {
      std::string e = end["error"].get<std::string>();
      if (!collector.last_error_log().empty()) e += ": " + collector.last_error_log();
      result.error = e;
    }
    if (end.contains("failure_frame") && !end["failure_frame"].is_null())
      result.failure_frame = end["failure_frame"].get<int64_t>();
    result.skipped = end.value("frames_skipped", int64_t{0});
    if (end.contains("harness")) result.harness = end["harness"];
    if (end.contains("reports")) result.reports = end["reports"];
    if (end.contains("heap_end_bytes") && !end["heap_end_bytes"].is_null())
      result.heap_end = end["heap_end_bytes"].get<int64_t>();
    if (end.contains("concurrent_phases")) {
      const auto& c = end["concurrent_phases"];
      for (const auto& name : c.value("phases", nlohmann::json::array())) {
        auto it = std::find(result.phases.begin(), result.phases.end(), name.get<std::string>());
        if (it != result.phases.end()) result.mark_concurrent(static_cast<size_t>(it - result.phases.begin()));
      }
      result.concurrent_unfinished = c.value("unfinished", int64_t{0});
    }
    if (end.value("misuse_count", uint64_t{0}) > 0 && result.log.size() < 100)
      result.log.push_back({{"level", "plugin-misbehaving"},
                            {"message", std::to_string(end["misuse_count"].get<uint64_t>()) + " host API misuse(s)"}});
  }
  if (!collector.began()) writer.begin_algorithm(spec.alias, {}, {}, spec.schedule.primary_in_window);
  writer.end_algorithm();
  destroy_shared_status(status);
  return result;
}

}  // namespace slamperf::run
