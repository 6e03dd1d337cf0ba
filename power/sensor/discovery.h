// Finds the sensors a board profile names, under an injectable sysfs root. Bus and hwmon
// numbers change between kernels and boots, so rules match drivers, I2C addresses and
// channel labels, never fixed paths.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sensor/rail_sensor.h"

namespace slamperf::power {

// One way to find one rail (several rules may name the same rail: vendor and mainline).
struct SensorRule {
  std::string rail;     // name to report ("A15"); for powercap/hwmon: "" = every zone/chip
  std::string driver;   // ina231-vendor | ina231-hwmon | ina3221x-iio | ina3221-hwmon |
                        // powercap | hwmon
  int address = -1;     // I2C address (0x40...), -1 = any
  std::string label;    // channel label for INA3221 ("VDD_IN"); defaults to rail
  std::string parent;   // parent rail, copied to the sensor
  double period_s = 0;  // declared refresh period, used when sysfs does not say
};

struct DiscoveryResult {
  std::vector<RailSensor> sensors;   // one per rail found (first matching rule wins)
  std::vector<std::string> missing;  // "<rail>: <why>" for rails no rule found
};

// open_readers=false only probes (for `boards detect`), without holding files open.
DiscoveryResult discover_sensors(const std::filesystem::path& root,
                                 const std::vector<SensorRule>& rules, bool open_readers = true);

// Per-driver finders (power/<driver>/); each appends what it found and returns the count.
int find_ina231_vendor(const std::filesystem::path& root, const SensorRule& rule, bool open,
                       std::vector<RailSensor>& out, std::string& why);
int find_ina231_hwmon(const std::filesystem::path& root, const SensorRule& rule, bool open,
                      std::vector<RailSensor>& out, std::string& why);
int find_ina3221x_iio(const std::filesystem::path& root, const SensorRule& rule, bool open,
                      std::vector<RailSensor>& out, std::string& why);
int find_ina3221_hwmon(const std::filesystem::path& root, const SensorRule& rule, bool open,
                       std::vector<RailSensor>& out, std::string& why);
int find_powercap(const std::filesystem::path& root, const SensorRule& rule, bool open,
                  std::vector<RailSensor>& out, std::string& why);
int find_hwmon(const std::filesystem::path& root, const SensorRule& rule, bool open,
               std::vector<RailSensor>& out, std::string& why);

// Helpers shared by the finders.
// I2C device directory name "<bus>-00<addr>" -> address, or -1.
int i2c_address_of(const std::string& dirname);
std::vector<std::filesystem::path> sorted_entries(const std::filesystem::path& dir);
std::string relative_to_root(const std::filesystem::path& root, const std::filesystem::path& p);

}  // namespace slamperf::power
