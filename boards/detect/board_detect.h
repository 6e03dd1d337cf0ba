// Identifies the board under a sysfs root (device-tree model, then which sensors answer) and
// gathers what `boards detect` prints and run manifests record: clusters, rails found with
// their refresh periods, cpufreq governors and frequencies, temperatures.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "boards/profile/board_profile.h"
#include "power/sensor/discovery.h"

namespace slamperf::boards {

struct CpuState {
  int cpu = 0;
  std::string governor;       // "" if no cpufreq
  long cur_khz = -1, min_khz = -1, max_khz = -1;
  int capacity = -1;          // cpu_capacity (ARM), -1 if absent
};

struct Temperature {
  std::string zone;  // thermal zone type, or "tmu sensorN" on the XU3 vendor kernel
  double celsius = 0;
};

struct Detection {
  const BoardProfile* profile = nullptr;
  std::string model;   // device-tree model ("" when there is none)
  std::string reason;  // one line: why this profile
  power::DiscoveryResult sensors;
  std::vector<CpuState> cpus;
  std::vector<Temperature> temperatures;
};

// Device-tree model under root ("" if none): /proc/device-tree/model or
// /sys/firmware/devicetree/base/model, trailing NUL removed.
std::string device_tree_model(const std::filesystem::path& root);

// `board` is "auto" or a profile name. open_readers: hold the sensor files open (for
// sampling) rather than only probing them.
Detection detect_board(const std::filesystem::path& root, const std::string& board,
                       bool open_readers = false);

// Indices into `sensors` of the rails the profile sums as "total" (see scope_total).
std::vector<size_t> scope_indices(const BoardProfile& profile,
                                  const std::vector<power::RailSensor>& sensors,
                                  std::vector<std::string>* missing = nullptr);

std::vector<CpuState> read_cpu_states(const std::filesystem::path& root);
std::vector<Temperature> read_temperatures(const std::filesystem::path& root);

}  // namespace slamperf::boards
