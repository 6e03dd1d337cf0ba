// The interface every power back-end implements (one folder each: power/ina231/, power/ina3221/,
// power/hwmon/, power/rapl/), and the table that lists them. Board profiles name a back-end by
// its `driver`; discovery and the sensor simulator look it up here, never by comparing names.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "power/sensor/rail_sensor.h"

namespace slamperf::power {

// One way to find one rail (several rules may name the same rail: vendor and mainline).
struct SensorRule {
  std::string rail;     // name to report ("A15"); for powercap/hwmon: "" = every zone/chip
  std::string driver;   // a SensorBackend::driver
  int address = -1;     // I2C address (0x40...), -1 = any
  std::string label;    // channel label for INA3221 ("VDD_IN"); defaults to rail
  std::string parent;   // parent rail, copied to the sensor
  double period_s = 0;  // declared refresh period, used when sysfs does not say
};

// Finds what `rule` names under `root` (a real "/" or a fixture tree), appends one RailSensor
// per rail and returns the count; 0 with `why` saying what is missing. With `open`, each
// sensor's reader holds its files open; without, it only probes (`boards detect`).
using FindRails = int (*)(const std::filesystem::path& root, const SensorRule& rule, bool open,
                          std::vector<RailSensor>& out, std::string& why);

// What a simulated sensor publishes: bus voltage, power, and the running energy counter.
struct SimulatedValue {
  double volts = 0;
  double watts = 0;
  double energy_uj = 0;
};

// Writes `value` into the files of a sensor this back-end found in `dir` (its location without
// " channel N"), in the driver's own format, so readers see it as from the real driver.
using PublishSimulated = void (*)(const std::filesystem::path& dir, const std::string& channel,
                                  const SimulatedValue& value);

struct SensorBackend {
  std::string_view driver;   // profile `driver:` and RailSensor::driver
  FindRails find;
  PublishSimulated publish;  // nullptr: `boards simulate` leaves these sensors as they are
};

// Every back-end, in the order the documentation lists them.
std::span<const SensorBackend> sensor_backends();
// nullptr when no back-end has that driver name.
const SensorBackend* find_sensor_backend(std::string_view driver);

// Each back-end's functions (power/<folder>/), listed in sensor_backends.cpp.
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
void publish_ina231_vendor(const std::filesystem::path& dir, const std::string& channel,
                           const SimulatedValue& value);
void publish_ina231_hwmon(const std::filesystem::path& dir, const std::string& channel,
                          const SimulatedValue& value);
void publish_ina3221x_iio(const std::filesystem::path& dir, const std::string& channel,
                          const SimulatedValue& value);
void publish_ina3221_hwmon(const std::filesystem::path& dir, const std::string& channel,
                           const SimulatedValue& value);
void publish_powercap(const std::filesystem::path& dir, const std::string& channel,
                      const SimulatedValue& value);

}  // namespace slamperf::power
