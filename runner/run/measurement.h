// Extension point of `slamperf run` for measurements beyond time and memory: power sampling
// and energy per frame, PAPI counters, CPU-cluster pinning, GPIO frame markers (power/).
//
// A provider registers itself (SLAMPERF_MEASUREMENT) with its command-line options; `run`
// creates one Measurement per provider whose options were given. Calls, in order:
//
//   parent: begin_run()                               once, before any algorithm
//   for each algorithm (child process, see algorithm_child.cpp):
//     child:  child_setup()                           after fork, before plugin configure
//     child:  { child_frame_begin() [timed window] child_frame_end(values) }*
//     parent: end_algorithm()                         after the child exited
//   parent: end_run()                                 once, after all algorithms
//
// child_frame_begin/child_frame_end are on the hot path, just outside the timed window:
// no allocation, no logging, no I/O beyond reading counters.
#pragma once

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace slamperf::run {

// One processed frame of one algorithm, in CLOCK_MONOTONIC nanoseconds.
struct FrameInterval {
  int64_t begin_ns = 0;
  int64_t end_ns = 0;
};

// frames.csv loaded after the run, so measurements can add columns (e.g. energy per rail);
// the runner rewrites frames.csv atomically afterwards when columns were added. Columns every row has:
// "algorithm", "frame", "timestamp_ns", "begin_ns", "end_ns", "duration_s", ...
struct FrameTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // -1 if absent
  void add_column(const std::string& name, std::vector<std::string> values);  // one per row
};

struct RunInfo {
  std::filesystem::path output_dir;
  std::vector<std::string> aliases;  // algorithms in run order
};

class Measurement {
 public:
  virtual ~Measurement() = default;
  virtual std::string name() const = 0;

  // [parent] Before any algorithm: open sensors, measure the idle baseline, start samplers.
  // Throw UserError for a configuration that cannot work (unknown board, missing sysfs).
  virtual void begin_run(const RunInfo& info) { (void)info; }

  // [child] After fork, before the plugin is configured (pinning, counter set-up).
  virtual void child_setup(const std::string& alias) { (void)alias; }
  // [child] Names of the per-frame counter columns this measurement produces (written to
  // frames.csv as given, e.g. "papi_PAPI_TOT_CYC"); read once, right after child_setup.
  virtual std::vector<std::string> counter_columns() const { return {}; }
  // [child, hot path] Just before and just after each frame's timed window.
  virtual void child_frame_begin() {}
  // `values` has counter_columns().size() slots; leave -1 where a value is unavailable.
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

  // [parent] After all algorithms: stop samplers, write extra files (power.csv), add
  // per-frame columns, and record context in the manifest (under "measurements.<name>").
  virtual void end_run(FrameTable& frames, nlohmann::json& summary, nlohmann::json& manifest) {
    (void)frames, (void)summary, (void)manifest;
  }
};

// A measurement provider: its options, and a factory that returns nullptr when the user did
// not ask for it.
struct MeasurementProvider {
  const char* name;
  void (*add_options)(boost::program_options::options_description& options);
  std::unique_ptr<Measurement> (*create)(const boost::program_options::variables_map& vm);
};

void register_measurement(const MeasurementProvider& provider);
const std::vector<MeasurementProvider>& measurement_providers();

struct MeasurementRegistrar {
  explicit MeasurementRegistrar(const MeasurementProvider& p) { register_measurement(p); }
};

}  // namespace slamperf::run

#define SLAMPERF_MEASUREMENT_CONCAT2(a, b) a##b
#define SLAMPERF_MEASUREMENT_CONCAT(a, b) SLAMPERF_MEASUREMENT_CONCAT2(a, b)
// SLAMPERF_MEASUREMENT(provider): registers a MeasurementProvider from a source file that is
// compiled into the slamperf executable (target_sources(slamperf PRIVATE ...)).
#define SLAMPERF_MEASUREMENT(provider)                                                      \
  static const ::slamperf::run::MeasurementRegistrar SLAMPERF_MEASUREMENT_CONCAT(           \
      slamperf_measurement_, __LINE__)(provider)
