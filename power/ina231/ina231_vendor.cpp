// ODROID-XU3 INA231 through the Hardkernel vendor driver (3.4/3.10 kernels):
// /sys/bus/i2c/drivers/INA231/<bus>-00<addr>/{sensor_W,enable,update_period,sensor_name}.
// The sensors boot disabled (enable = 0): we write 1 before sampling (facts §1.2).
#include <cstdio>
#include <fstream>

#include "sensor/discovery.h"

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
    RailSensor s;
    s.rail = rule.rail;
    s.driver = "ina231-vendor";
    s.location = relative_to_root(root, dir);
    s.parent = rule.parent;
    s.kind = ReadingKind::power_w;
    s.reconstruction = Reconstruction::held_backward;
    // "263808 usec": the hrtimer period at which the driver refreshes its cached value.
    auto period_us = read_number(dir / "update_period");
    s.period_s = period_us ? *period_us * 1e-6 : rule.period_s;
    if (open) {
      if (!enable_sensor(dir)) {
        why = s.location + "/enable is 0 and cannot be written (run as root)";
        return 0;
      }
      std::vector<HeldFile> files;
      files.emplace_back(dir / "sensor_W");
      s.reader = std::make_unique<SysfsRailReader>(std::move(files), 1.0);
    }
    out.push_back(std::move(s));
    return 1;
  }
  char addr[8];
  std::snprintf(addr, sizeof addr, "%04x", rule.address);
  why = std::string("no INA231/*-") + addr + " with sensor_W";
  return 0;
}

}  // namespace slamperf::power
