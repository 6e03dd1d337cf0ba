// `run --papi EVENT,...`: hardware counters per frame, read in the algorithm's child around
// the timed window; one frames.csv column per event ("papi_<EVENT>").
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "power/papi/frame_counters.h"
#include "runner/run/providers/provider_table.h"

namespace slamperf::run {

class PapiMeasurement final : public Measurement {
 public:
  // papi_factory: counting through a fake instead of libpapi (tests); empty for libpapi.
  explicit PapiMeasurement(std::vector<std::string> events,
                           std::function<std::unique_ptr<power::PapiApi>()> papi_factory = {});

  std::string name() const override { return "papi"; }
  std::vector<std::string> frame_columns() const override;
  void child_setup(const std::string& alias) override;
  void child_frame_begin() override;
  void child_frame_end(std::span<int64_t> values) override;
  nlohmann::json child_report() const override;

 private:
  std::vector<std::string> events_;
  std::function<std::unique_ptr<power::PapiApi>()> papi_factory_;
  std::unique_ptr<power::FrameCounters> counters_;  // child side
};

MeasurementProvider papi_provider();

}  // namespace slamperf::run
