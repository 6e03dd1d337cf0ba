// Extension point of `slamperf run` for measurements beyond time and memory: power sampling
// and energy per frame, CPU pinning, PAPI counters, GPIO frame markers, board GPU memory
// (runner/run/providers/, one provider each).
//
// `run` creates one Measurement per provider whose options were given. Calls, in order:
//
//   parent: frame_columns()                           once, before frames.csv's header is written
//   parent: begin_run()                               once, before any algorithm
//   for each algorithm (child process, see algorithm_child.cpp):
//     child:  child_setup()                           after fork, before plugin configure
//     child:  { child_frame_begin() [timed window] child_frame_end(values) }*
//     parent: end_algorithm()                         after the child exited
//   parent: end_run()                                 once, after all algorithms
//
// child_frame_begin/child_frame_end are on the hot path, just outside the timed window:
// no allocation, no logging, no I/O beyond reading counters. frames.csv is written once, row
// by row: what a measurement knows only after a frame (energy integrated from power samples)
// goes into a file of its own, keyed by algorithm and frame.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace slamperf::run {

// One processed frame of one algorithm, in CLOCK_MONOTONIC nanoseconds.
struct FrameInterval {
  int64_t frame = 0;  // dataset frame index, as in frames.csv
  int64_t begin_ns = 0;
  int64_t end_ns = 0;
};

struct RunInfo {
  std::filesystem::path output_dir;
  std::vector<std::string> aliases;  // algorithms in run order
};

class Measurement {
 public:
  virtual ~Measurement() = default;
  // Key of its blocks in manifest.json (run level and per algorithm).
  virtual std::string name() const = 0;

  // [parent] Names of the per-frame columns it adds to frames.csv (e.g. "papi_PAPI_TOT_CYC"),
  // fixed for the whole run; asked once, before the first frame of any algorithm.
  virtual std::vector<std::string> frame_columns() const { return {}; }

  // [parent] Before any algorithm: open sensors, measure the idle baseline, start samplers.
  // Throw UserError for a configuration that cannot work (unknown board, missing sysfs).
  virtual void begin_run(const RunInfo& info) { (void)info; }

  // [child] After fork, before the plugin is configured (pinning, counter set-up).
  virtual void child_setup(const std::string& alias) { (void)alias; }
  // [child, hot path] Just before and just after each frame's timed window.
  virtual void child_frame_begin() {}
  // `values` has frame_columns().size() slots; leave -1 where a value is unavailable.
  virtual void child_frame_end(std::span<int64_t> values) { (void)values; }
  // [child] Facts to record in the manifest under the algorithm's "measurements.<name>"
  // (e.g. the binding), read as the child finishes, after the plugin's clean.
  virtual nlohmann::json child_report() const { return nlohmann::json::object(); }

  // [parent] After one algorithm finished (or failed): its frames, and its block of
  // summary.json to extend (e.g. "energy").
  virtual void end_algorithm(const std::string& alias, std::span<const FrameInterval> frames,
                             nlohmann::json& summary_block) {
    (void)alias, (void)frames, (void)summary_block;
  }

  // [parent] After all algorithms: stop samplers, write its own files (power.csv, energy per
  // frame), complete the summary blocks and record context in the manifest (under
  // "measurements.<name>").
  virtual void end_run(nlohmann::json& summary, nlohmann::json& manifest) { (void)summary, (void)manifest; }
};

}  // namespace slamperf::run
