// ODROID-XU3 INA231 on mainline kernels: the upstream ina2xx hwmon driver,
// /sys/bus/i2c/devices/<bus>-00<addr>/hwmon/hwmonN/{name,power1_input (uW),update_interval (ms)}.
// Matched on the I2C address; hwmonN numbering is not stable (facts §1.3).
#include <cstdio>

#include "sensor/discovery.h"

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
      RailSensor s;
      s.rail = rule.rail;
      s.driver = "ina231-hwmon";
      s.location = relative_to_root(root, hw);
      s.parent = rule.parent;
      s.kind = ReadingKind::power_w;
      s.reconstruction = Reconstruction::held_backward;
      auto interval_ms = read_number(hw / "update_interval");
      s.period_s = interval_ms ? *interval_ms * 1e-3 : rule.period_s;
      if (open) {
        std::vector<HeldFile> files;
        files.emplace_back(hw / "power1_input");
        s.reader = std::make_unique<SysfsRailReader>(std::move(files), 1e-6);  // uW -> W
      }
      out.push_back(std::move(s));
      return 1;
    }
  }
  char addr[8];
  std::snprintf(addr, sizeof addr, "%04x", rule.address);
  why = std::string("no i2c/devices/*-") + addr + "/hwmon/hwmon*/power1_input of an ina2xx";
  return 0;
}

}  // namespace slamperf::power
