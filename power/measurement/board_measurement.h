// `slamperf run` measurement "power" (runner/run/measurement.h): board detection, the power
// sampler and energy per frame, cluster pinning, PAPI counters, GPIO frame markers and Tegra
// nvmap GPU memory, configured by --board/--power/--pin/--papi/--gpio-marker/--sysfs-root.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "attribution/energy_report.h"
#include "gpio/frame_marker.h"
#include "papi/frame_counters.h"
#include "pinning/cpu_topology.h"
#include "run/measurement.h"
#include "sampler/power_sampler.h"

namespace slamperf::power {

struct BoardMeasurementOptions {
  std::string board = "auto";
  std::filesystem::path sysfs_root = "/";
  bool power = false;
  double rate_hz = 0;          // 0: automatic (>= 4x the fastest sensor, 20..1000 Hz)
  double idle_baseline_s = 10; // before and after the run
  std::vector<std::string> papi_events;
  std::optional<std::string> gpio_marker;
  std::optional<std::string> pin;
  std::filesystem::path topology_xml;  // tests: a saved hwloc topology instead of this machine
  // Tests: counting through a fake instead of libpapi, and a fake marker.
  std::function<std::unique_ptr<PapiApi>()> papi_factory;
  std::function<std::unique_ptr<FrameMarker>(const GpioLine&)> marker_factory;
};

class BoardMeasurement final : public run::Measurement {
 public:
  explicit BoardMeasurement(BoardMeasurementOptions options);
  ~BoardMeasurement() override;

  std::string name() const override { return "power"; }
  void begin_run(const run::RunInfo& info) override;
  void child_setup(const std::string& alias) override;
  std::vector<std::string> counter_columns() const override;
  void child_frame_begin() override;
  void child_frame_end(std::span<int64_t> values) override;
  nlohmann::json child_report() const override;
  void end_algorithm(const std::string& alias, std::span<const run::FrameInterval> frames,
                     nlohmann::json& summary_block) override;
  void end_run(run::FrameTable& frames, nlohmann::json& summary, nlohmann::json& manifest) override;

 private:
  struct State;
  BoardMeasurementOptions options_;
  std::unique_ptr<State> s_;
};

}  // namespace slamperf::power
