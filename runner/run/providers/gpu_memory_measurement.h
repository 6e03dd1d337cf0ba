// Board-side GPU memory of the algorithm's process: on Tegra, nvmap's debugfs polled at 10 Hz
// by the parent for the running child's pid; after the run, the latest poll at or before each
// frame's end goes into gpu_nvmap.csv (algorithm, frame, gpu_nvmap_bytes). Runs with the board
// measurements (--board, --sysfs-root, --power); no file where nvmap cannot be read.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "runner/run/providers/frame_log.h"
#include "runner/run/providers/provider_table.h"

namespace slamperf::run {

class GpuMemoryMeasurement final : public Measurement {
 public:
  explicit GpuMemoryMeasurement(std::shared_ptr<BoardContext> board);
  ~GpuMemoryMeasurement() override;

  std::string name() const override { return "gpu_memory"; }
  void begin_run(const RunInfo& info) override;
  void child_setup(const std::string& alias) override;
  void end_algorithm(const std::string& alias, std::span<const FrameInterval> frames,
                     nlohmann::json& summary_block) override;
  void end_run(nlohmann::json& summary, nlohmann::json& manifest) override;

 private:
  void stop_polling();

  struct SharedPid;  // written by the child, read by the poller: shared across fork
  std::shared_ptr<BoardContext> board_;
  RunInfo info_;
  SharedPid* child_ = nullptr;
  bool available_ = false;
  std::thread poller_;
  std::atomic<bool> polling_{false};
  std::mutex mutex_;
  std::vector<std::pair<int64_t, int64_t>> samples_;  // (t_ns, bytes)
  FrameLog frames_;
};

MeasurementProvider gpu_memory_provider();

}  // namespace slamperf::run
