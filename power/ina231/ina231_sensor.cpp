#include "power/ina231/ina231_sensor.h"

#include <cstdio>

namespace slamperf::power {

RailSensor ina231_power_sensor(const std::filesystem::path& root, const SensorRule& rule, const char* driver,
                               const std::filesystem::path& dir, std::optional<double> period_s, bool open,
                               const std::filesystem::path& value_file, double to_watts) {
  RailSensor s;
  s.rail = rule.rail;
  s.driver = driver;
  s.location = relative_to_root(root, dir);
  s.parent = rule.parent;
  s.kind = ReadingKind::power_w;
  s.reconstruction = Reconstruction::held_backward;
  s.period_s = period_s ? *period_s : rule.period_s;
  if (open) {
    std::vector<HeldFile> files;
    files.emplace_back(value_file);
    s.reader = std::make_unique<SysfsRailReader>(std::move(files), to_watts);
  }
  return s;
}

std::string i2c_address_digits(int address) {
  char digits[8];
  std::snprintf(digits, sizeof digits, "%04x", address);
  return digits;
}

}  // namespace slamperf::power
