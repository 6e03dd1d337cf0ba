// `run --power`: samples the board's power rails (sampler thread in the parent), measures the
// idle baseline before and after the run, and attributes energy to frames: an "energy" block
// per algorithm in summary.json, the raw samples in power.csv and the energy per frame in
// frame_energy.csv (algorithm, frame, energy_<rail>_j, energy_total_j,
// energy_resolution_limited).
#pragma once

#include <memory>
#include <vector>

#include "power/attribution/energy_report.h"
#include "power/sampler/power_sampler.h"
#include "runner/run/providers/frame_log.h"
#include "runner/run/providers/provider_table.h"

namespace slamperf::run {

struct PowerOptions {
  double rate_hz = 0;           // 0: automatic (>= 4x the fastest sensor, 20..1000 Hz)
  double idle_baseline_s = 10;  // before and after the run
};

class PowerMeasurement final : public Measurement {
 public:
  PowerMeasurement(PowerOptions options, std::shared_ptr<BoardContext> board);
  ~PowerMeasurement() override;

  std::string name() const override { return "power"; }
  void begin_run(const RunInfo& info) override;
  void end_algorithm(const std::string& alias, std::span<const FrameInterval> frames,
                     nlohmann::json& summary_block) override;
  void end_run(nlohmann::json& summary, nlohmann::json& manifest) override;

 private:
  // Waits until every sensor has published the energy up to `t_ns`.
  void wait_for_samples_up_to(int64_t t_ns) const;

  PowerOptions options_;
  std::shared_ptr<BoardContext> board_;
  RunInfo info_;
  std::unique_ptr<power::PowerSampler> sampler_;
  std::vector<size_t> scope_;
  std::vector<int> sampler_cpus_;
  power::TimeInterval idle_before_{}, idle_after_{};
  FrameLog frames_;
};

MeasurementProvider power_provider();

}  // namespace slamperf::run
