// `slamperf boards simulate`: keeps a fixture sysfs tree alive. Every sensor found in the tree
// (through the same discovery as a run) gets a new value at its real refresh period; power
// follows CPU load (system-wide, or one process's), so a demo run shows plausible energy.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "boards/profile/board_profile.h"

namespace slamperf::boards {

struct SimulatorOptions {
  std::filesystem::path root;
  double duration_s = 0;  // 0: until stop is set (SIGINT/SIGTERM)
  int pid = 0;            // follow this process's CPU use; 0: whole machine
  double fixed_load = -1; // 0..1 overrides the measured load (tests); -1: measure
};

struct SimulatorStats {
  size_t sensors = 0;
  size_t updates = 0;
};

// Throws UserError if the tree holds none of the profile's sensors.
SimulatorStats run_simulator(const BoardProfile& profile, const SimulatorOptions& options,
                             const std::atomic<bool>& stop);

}  // namespace slamperf::boards
