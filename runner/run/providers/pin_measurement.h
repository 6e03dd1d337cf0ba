// `run --pin`: binds each algorithm's process to a CPU set chosen from the hwloc topology and
// the board profile's clusters, and records the binding actually applied.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "power/pinning/cpu_topology.h"
#include "runner/run/providers/provider_table.h"

namespace slamperf::run {

class PinMeasurement final : public Measurement {
 public:
  // topology_xml: a saved hwloc topology instead of this machine's (tests).
  PinMeasurement(std::string request, std::shared_ptr<BoardContext> board, std::filesystem::path topology_xml = {});

  std::string name() const override { return "pin"; }
  void begin_run(const RunInfo& info) override;
  void child_setup(const std::string& alias) override;
  nlohmann::json child_report() const override;
  void end_run(nlohmann::json& summary, nlohmann::json& manifest) override;

 private:
  std::string request_;
  std::shared_ptr<BoardContext> board_;
  std::filesystem::path topology_xml_;
  std::optional<power::CpuTopology> topology_;
  std::optional<power::CpuChoice> choice_;
  std::vector<int> bound_;  // child side
  std::string bind_error_;
};

MeasurementProvider pin_provider();

}  // namespace slamperf::run
