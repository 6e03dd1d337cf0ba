// PAPI counters per frame: set up once in the algorithm's child process, then reset at frame
// begin and read at frame end (no allocation on that path). Any failure (no PMU, disabled
// component, paranoid level, unknown event) becomes a warning naming the reason and the
// counters read as unavailable; the run goes on (docs/power.md, PAPI).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "power/papi/papi_api.h"

namespace slamperf::power {

class FrameCounters {
 public:
  FrameCounters(std::unique_ptr<PapiApi> api, std::vector<std::string> events,
                std::string paranoid_path = "/proc/sys/kernel/perf_event_paranoid");

  // Initialises PAPI and starts the event set; returns true if counting.
  bool setup();
  bool counting() const { return counting_; }
  const std::vector<std::string>& events() const { return events_; }
  // One line per problem, e.g. "PAPI_TOT_CYC: Component containing event is disabled (-25)".
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::string paranoid_level() const { return paranoid_; }

  void frame_begin();
  // Writes one value per event; -1 where unavailable.
  void frame_end(std::span<int64_t> values);

 private:
  std::unique_ptr<PapiApi> api_;
  std::vector<std::string> events_;
  std::string paranoid_path_;
  std::string paranoid_;
  std::vector<std::string> warnings_;
  std::vector<int> slot_;            // event index -> position in the PAPI set, -1 if not added
  std::vector<long long> readings_;  // preallocated
  int eventset_ = -1;
  bool counting_ = false;
};

}  // namespace slamperf::power
