// Jetson INA3221 on L4T 34-36 (JetPack 5/6): the upstream ina3221 hwmon driver,
// /sys/bus/i2c/drivers/ina3221/<bus>-00<addr>/hwmon/hwmonN/{in<ch>_label,in<ch>_input (mV),
// curr<ch>_input (mA),update_interval (ms)}, ch = 1..3. There is no power file: P = V x I.
// Label "NC" = not connected; in7 is the sum of shunt voltages, never a rail.
#include "power/sensor/discovery.h"

namespace slamperf::power {

namespace fs = std::filesystem;

int find_ina3221_hwmon(const fs::path& root, const SensorRule& rule, bool open,
                       std::vector<RailSensor>& out, std::string& why) {
  const std::string label = rule.label.empty() ? rule.rail : rule.label;
  const fs::path drivers = under_root(root, "/sys/bus/i2c/drivers/ina3221");
  for (const auto& dev : sorted_entries(drivers)) {
    int addr = i2c_address_of(dev.filename().string());
    if (addr < 0 || (rule.address >= 0 && addr != rule.address)) continue;
    for (const auto& hw : sorted_entries(dev / "hwmon")) {
      for (int ch = 1; ch <= 3; ++ch) {
        const std::string c = std::to_string(ch);
        auto name = read_attribute(hw / ("in" + c + "_label"));
        if (!name || *name != label || *name == "NC") continue;
        if (!fs::exists(hw / ("in" + c + "_input")) || !fs::exists(hw / ("curr" + c + "_input")))
          continue;
        RailSensor s;
        s.rail = rule.rail;
        s.driver = "ina3221-hwmon";
        s.location = relative_to_root(root, hw) + " channel " + c;
        s.parent = rule.parent;
        s.kind = ReadingKind::power_w;
        s.reconstruction = Reconstruction::held_backward;
        auto interval_ms = read_number(hw / "update_interval");
        s.period_s = interval_ms && *interval_ms > 0 ? *interval_ms * 1e-3 : rule.period_s;
        if (open) {
          std::vector<HeldFile> files;
          files.emplace_back(hw / ("in" + c + "_input"));
          files.emplace_back(hw / ("curr" + c + "_input"));
          s.reader = std::make_unique<SysfsRailReader>(std::move(files), 1e-6);  // mV*mA -> W
        }
        out.push_back(std::move(s));
        return 1;
      }
    }
  }
  why = "no ina3221/*/hwmon/hwmon*/in*_label = " + label;
  return 0;
}

// No power file: readers compute V x I, so the simulator keeps the voltage fixed and the
// current precise.
void publish_ina3221_hwmon(const fs::path& dir, const std::string& channel, const SimulatedValue& value) {
  rewrite_attribute(dir / ("in" + channel + "_input"), integer_attribute(value.volts * 1e3));
  rewrite_attribute(dir / ("curr" + channel + "_input"),
                    integer_attribute(value.watts / value.volts * 1e3));
}

}  // namespace slamperf::power
