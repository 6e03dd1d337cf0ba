// Finds the sensors a board profile names, under an injectable sysfs root. Bus and hwmon
// numbers change between kernels and boots, so rules match drivers, I2C addresses and
// channel labels, never fixed paths.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "power/sensor/sensor_backend.h"

namespace slamperf::power {

struct DiscoveryResult {
  std::vector<RailSensor> sensors;   // one per rail found (first matching rule wins)
  std::vector<std::string> missing;  // "<rail>: <why>" for rails no rule found
};

// open_readers=false only probes (for `boards detect`), without holding files open.
DiscoveryResult discover_sensors(const std::filesystem::path& root,
                                 const std::vector<SensorRule>& rules, bool open_readers = true);

// Helpers shared by the back-ends.
// I2C device directory name "<bus>-00<addr>" -> address, or -1.
int i2c_address_of(const std::string& dirname);
std::vector<std::filesystem::path> sorted_entries(const std::filesystem::path& dir);
std::string relative_to_root(const std::filesystem::path& root, const std::filesystem::path& p);

}  // namespace slamperf::power
