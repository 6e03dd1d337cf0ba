// What the two INA231 back-ends (the vendor driver, ina231_vendor.cpp, and the mainline
// ina2xx hwmon driver, ina231_hwmon.cpp) share once they have found a rail's directory: both drivers cache one power
// value that they refresh every period, so the sampler holds each reading back to the previous
// refresh (docs/power.md, energy per frame).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "power/sensor/discovery.h"

namespace slamperf::power {

// The rail of `rule` found at `dir` under `root`, refreshed every `period_s` (the rule's declared
// period where sysfs does not say). With `open`, its reader holds `value_file` open and scales
// its number to watts by `to_watts`.
RailSensor ina231_power_sensor(const std::filesystem::path& root, const SensorRule& rule, const char* driver,
                               const std::filesystem::path& dir, std::optional<double> period_s, bool open,
                               const std::filesystem::path& value_file, double to_watts);

// The four hex digits of an I2C address as sysfs names a device ("<bus>-0040"), for messages.
std::string i2c_address_digits(int address);

}  // namespace slamperf::power
