// ODROID-XU3 INA231 through the Hardkernel vendor driver (3.4/3.10 kernels):
// /sys/bus/i2c/drivers/INA231/<bus>-00<addr>/{sensor_W,enable,update_period,sensor_name}.
// The sensors boot disabled (enable = 0): we write 1 before sampling.
#include <algorithm>
#include <cstdio>
#include <fstream>

#include "power/ina231/ina231_sensor.h"

namespace slamperf::power {

namespace fs = std::filesystem;

namespace {

bool enable_sensor(const fs::path& dir) {
  auto state = read_number(dir / "enable");
  if (state && *state != 0) return true;
  std::ofstream out(dir / "enable");
  out << "1\n";
  out.flush();
  return static_cast<bool>(out);
}

std::string fixed6(double v) {  // the driver's "%d.%06d\n"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f\n", std::max(0.0, v));
  return buf;
}

}  // namespace

int find_ina231_vendor(const fs::path& root, const SensorRule& rule, bool open,
                       std::vector<RailSensor>& out, std::string& why) {
  const fs::path drivers = under_root(root, "/sys/bus/i2c/drivers/INA231");
  if (!fs::is_directory(drivers)) {
    why = "no /sys/bus/i2c/drivers/INA231 (vendor driver not loaded)";
    return 0;
  }
  for (const auto& dir : sorted_entries(drivers)) {
    if (i2c_address_of(dir.filename().string()) != rule.address) continue;
    if (!fs::exists(dir / "sensor_W")) continue;
    if (open && !enable_sensor(dir)) {
      why = relative_to_root(root, dir) + "/enable is 0 and cannot be written (run as root)";
      return 0;
    }
    // "263808 usec": the hrtimer period at which the driver refreshes its cached value.
    auto period_us = read_number(dir / "update_period");
    out.push_back(ina231_power_sensor(root, rule, "ina231-vendor", dir,
                                      period_us ? std::optional(*period_us * 1e-6) : std::nullopt, open,
                                      dir / "sensor_W", 1.0));
    return 1;
  }
  why = "no INA231/*-" + i2c_address_digits(rule.address) + " with sensor_W";
  return 0;
}

void publish_ina231_vendor(const fs::path& dir, const std::string&, const SimulatedValue& value) {
  const auto enabled = read_number(dir / "enable");
  const double watts = enabled && *enabled != 0 ? value.watts : 0;  // a disabled INA231 never refreshes
  rewrite_attribute(dir / "sensor_V", fixed6(watts > 0 ? value.volts : 0));
  rewrite_attribute(dir / "sensor_A", fixed6(watts / value.volts));
  rewrite_attribute(dir / "sensor_W", fixed6(watts));
}

}  // namespace slamperf::power
