// GPU memory of one process on Tegra, from debugfs /sys/kernel/debug/nvmap/iovmm/maps
// (root and a mounted debugfs): lines "user <name> <pid> <size>K"
// and a "total <size>K" line. Tegra GPUs share DRAM, so this is the nvmap view, not NVML.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace slamperf::power {

struct NvmapUsage {
  int64_t process_bytes = 0;  // sum of the lines of that pid
  int64_t total_bytes = 0;    // the "total" line
};

// Parses the text of iovmm/maps; nullopt if it is not in that format.
std::optional<NvmapUsage> parse_nvmap_maps(const std::string& text, int pid);

// Reads <root>/sys/kernel/debug/nvmap/iovmm/maps; nullopt when absent (not a Jetson, not
// root, or debugfs not mounted).
std::optional<NvmapUsage> read_nvmap(const std::filesystem::path& root, int pid);

inline constexpr const char* kNvmapSource = "tegra nvmap debugfs (/sys/kernel/debug/nvmap/iovmm/maps)";

}  // namespace slamperf::power
