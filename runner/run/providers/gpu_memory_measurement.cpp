#include "runner/run/providers/gpu_memory_measurement.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <new>

#include "power/gpumem/nvmap.h"
#include "power/sampler/power_sampler.h"

namespace po = boost::program_options;

namespace slamperf::run {

struct GpuMemoryMeasurement::SharedPid {
  std::atomic<int> pid{0};
};

GpuMemoryMeasurement::GpuMemoryMeasurement(std::shared_ptr<BoardContext> board) : board_(std::move(board)) {}

GpuMemoryMeasurement::~GpuMemoryMeasurement() {
  stop_polling();
  if (child_) munmap(child_, sizeof(SharedPid));
}

void GpuMemoryMeasurement::stop_polling() {
  if (polling_.exchange(false) && poller_.joinable()) poller_.join();
}

void GpuMemoryMeasurement::begin_run(const RunInfo& info) {
  info_ = info;
  board_->resolve();
  available_ = power::read_nvmap(board_->sysfs_root(), 0).has_value();
  if (!available_) return;
  void* shared = mmap(nullptr, sizeof(SharedPid), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) {
    available_ = false;
    return;
  }
  child_ = new (shared) SharedPid();
  polling_ = true;
  poller_ = std::thread([this] {
    while (polling_.load()) {
      const int pid = child_->pid.load();
      if (pid > 0)
        if (auto u = power::read_nvmap(board_->sysfs_root(), pid)) {
          std::lock_guard lock(mutex_);
          samples_.emplace_back(power::monotonic_ns(), u->process_bytes);
        }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
}

void GpuMemoryMeasurement::child_setup(const std::string&) {
  if (child_) child_->pid.store(static_cast<int>(getpid()));
}

void GpuMemoryMeasurement::end_algorithm(const std::string& alias, std::span<const FrameInterval> frames,
                                         nlohmann::json&) {
  if (child_) child_->pid.store(0);
  frames_.add(alias, frames);
}

void GpuMemoryMeasurement::end_run(nlohmann::json&, nlohmann::json& manifest) {
  stop_polling();
  manifest["measurements"]["gpu_memory"] = {
      {"plugin_reported", "frames.csv gpu_bytes (host->gpu_memory)"},
      {"board_reader", available_ ? nlohmann::json(power::kNvmapSource) : nlohmann::json(nullptr)},
      {"file", available_ ? nlohmann::json("gpu_nvmap.csv") : nlohmann::json(nullptr)}};
  board_->record(manifest);
  if (!available_) return;
  std::lock_guard lock(mutex_);
  frames_.write_csv(info_.output_dir / "gpu_nvmap.csv", {"gpu_nvmap_bytes"}, [&](size_t k) {
    // Latest poll at or before the frame's end.
    const auto end = std::make_pair(frames_.frames()[k].end_ns, INT64_MAX);
    auto it = std::upper_bound(samples_.begin(), samples_.end(), end);
    return std::vector<std::string>{it == samples_.begin() ? "" : std::to_string(std::prev(it)->second)};
  });
}

namespace {

void add_options(po::options_description& options) {
  options.add_options()("gpu-memory", po::bool_switch(),
                        "poll the GPU memory the algorithm's process holds (Tegra nvmap debugfs, every 100 ms) "
                        "into gpu_nvmap.csv; also on with --power, --board or --sysfs-root");
}

std::unique_ptr<Measurement> create(const po::variables_map& vm, const std::shared_ptr<BoardContext>& board) {
  const auto on = [&](const char* name) { return vm.count(name) && vm[name].as<bool>(); };
  if (!board->given() && !on("power") && !on("gpu-memory")) return nullptr;
  return std::make_unique<GpuMemoryMeasurement>(board);
}

}  // namespace

MeasurementProvider gpu_memory_provider() { return {"gpu_memory", add_options, create}; }

}  // namespace slamperf::run
