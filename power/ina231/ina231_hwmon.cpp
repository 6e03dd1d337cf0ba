// ODROID-XU3 INA231 on mainline kernels: the upstream ina2xx hwmon driver,
// /sys/bus/i2c/devices/<bus>-00<addr>/hwmon/hwmonN/{name,power1_input (uW),update_interval (ms)}.
// Matched on the I2C address; hwmonN numbering is not stable across boots.
#include "power/ina231/ina231_sensor.h"

namespace slamperf::power {

namespace fs = std::filesystem;

int find_ina231_hwmon(const fs::path& root, const SensorRule& rule, bool open,
                      std::vector<RailSensor>& out, std::string& why) {
  const fs::path devices = under_root(root, "/sys/bus/i2c/devices");
  for (const auto& dev : sorted_entries(devices)) {
    if (i2c_address_of(dev.filename().string()) != rule.address) continue;
    for (const auto& hw : sorted_entries(dev / "hwmon")) {
      auto name = read_attribute(hw / "name");
      if (!name || name->rfind("ina2", 0) != 0 || !fs::exists(hw / "power1_input")) continue;
      auto interval_ms = read_number(hw / "update_interval");
      out.push_back(ina231_power_sensor(root, rule, "ina231-hwmon", hw,
                                        interval_ms ? std::optional(*interval_ms * 1e-3) : std::nullopt, open,
                                        hw / "power1_input", 1e-6));  // uW -> W
      return 1;
    }
  }
  why = "no i2c/devices/*-" + i2c_address_digits(rule.address) + "/hwmon/hwmon*/power1_input of an ina2xx";
  return 0;
}

void publish_ina231_hwmon(const fs::path& dir, const std::string&, const SimulatedValue& value) {
  rewrite_attribute(dir / "in1_input", integer_attribute(value.volts * 1e3));                  // mV
  rewrite_attribute(dir / "curr1_input", integer_attribute(value.watts / value.volts * 1e3));  // mA
  rewrite_attribute(dir / "power1_input", integer_attribute(value.watts * 1e6));               // uW
}

}  // namespace slamperf::power
