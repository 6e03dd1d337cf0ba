// What the parent learns about one algorithm while its child runs: every frame record (for
// statistics and the trajectory), the plugin's log, and the outcome. Turned into the
// algorithm's summary.json block after the child has exited.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runner/run/algorithm_spec.h"
#include "runner/run/child_protocol.h"
#include "runner/run/measurement.h"
#include "runner/trajectory/trajectory.h"

namespace slamperf::run {

struct AlgorithmResult {
  std::string status = "ok";  // ok | failed | crashed | timeout | interrupted | skipped
  std::optional<std::string> error;
  std::optional<int64_t> failure_frame;
  std::vector<std::string> phases;
  std::vector<double> durations_s;
  std::vector<double> cpu_s;
  std::vector<double> phase_total_s;
  std::vector<int64_t> phase_frames;
  // Per phase: ran as a concurrent phase (begun with concurrent_phase_begin), and the part of
  // phase_total_s that came from such work.
  std::vector<bool> phase_concurrent;
  std::vector<double> phase_concurrent_s;
  // Concurrent phase work begun but never ended; nullopt when the child did not report it.
  std::optional<int64_t> concurrent_unfinished;
  int64_t count_ok = 0, count_lost = 0, count_initialising = 0, count_failed = 0, skipped = 0;
  int64_t heap_peak = -1, rss_peak = -1, gpu_peak = -1;
  std::optional<int64_t> heap_end;
  std::vector<FrameInterval> intervals;
  Trajectory trajectory;
  nlohmann::json log = nlohmann::json::array();
  nlohmann::json harness = nlohmann::json::object();
  nlohmann::json reports = nlohmann::json::object();

  void add_frame(const FrameRecordWire& record, const int64_t* phase_ns);
  void add_concurrent(const ConcurrentPhaseWire& work);
  void mark_concurrent(size_t phase);
};

// The summary.json block of one algorithm (without the accuracy, harness and measurement
// blocks, which the run session adds).
nlohmann::json summary_block(const AlgorithmSpec& spec, const AlgorithmResult& result);

// What the outcome should not hide even when the status is "ok": [{"code", "message"}], e.g.
// "most_frames_lost" when more than half of the processed frames were LOST.
nlohmann::json result_warnings(const AlgorithmResult& result);

// numpy-compatible statistics (median: mean of the middle two; percentile: linear).
double percentile(std::vector<double> values, double p);

}  // namespace slamperf::run
