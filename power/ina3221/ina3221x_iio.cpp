// Jetson INA3221 on L4T <= 32 (JetPack 4): NVIDIA's ina3221x IIO driver,
// /sys/bus/i2c/drivers/ina3221x/<bus>-00<addr>/iio:deviceN/{rail_name_<ch>,in_power<ch>_input (mW)}.
// Channels are matched on rail_name, so bus and iio numbers may change; a channel without a
// readable rail_name is not connected.
#include "power/sensor/discovery.h"

namespace slamperf::power {

namespace fs = std::filesystem;

int find_ina3221x_iio(const fs::path& root, const SensorRule& rule, bool open,
                      std::vector<RailSensor>& out, std::string& why) {
  const std::string label = rule.label.empty() ? rule.rail : rule.label;
  const fs::path drivers = under_root(root, "/sys/bus/i2c/drivers/ina3221x");
  for (const auto& dev : sorted_entries(drivers)) {
    int addr = i2c_address_of(dev.filename().string());
    if (addr < 0 || (rule.address >= 0 && addr != rule.address)) continue;
    for (const auto& iio : sorted_entries(dev)) {
      if (iio.filename().string().rfind("iio:device", 0) != 0) continue;
      for (int ch = 0; ch < 3; ++ch) {
        const std::string c = std::to_string(ch);
        auto name = read_attribute(iio / ("rail_name_" + c));
        if (!name || *name != label || !fs::exists(iio / ("in_power" + c + "_input"))) continue;
        RailSensor s;
        s.rail = rule.rail;
        s.driver = "ina3221x-iio";
        s.location = relative_to_root(root, iio) + " channel " + c;
        s.parent = rule.parent;
        s.kind = ReadingKind::power_w;
        s.reconstruction = Reconstruction::held_backward;
        // polling_delay_<ch> ("0 ms") is the driver's poll, not the conversion time.
        s.period_s = rule.period_s;
        if (open) {
          std::vector<HeldFile> files;
          files.emplace_back(iio / ("in_power" + c + "_input"));
          s.reader = std::make_unique<SysfsRailReader>(std::move(files), 1e-3);  // mW -> W
        }
        out.push_back(std::move(s));
        return 1;
      }
    }
  }
  why = "no ina3221x/*/iio:device*/rail_name_* = " + label;
  return 0;
}

void publish_ina3221x_iio(const fs::path& dir, const std::string& channel, const SimulatedValue& value) {
  rewrite_attribute(dir / ("in_voltage" + channel + "_input"), integer_attribute(value.volts * 1e3));
  rewrite_attribute(dir / ("in_current" + channel + "_input"),
                    integer_attribute(value.watts / value.volts * 1e3));
  rewrite_attribute(dir / ("in_power" + channel + "_input"), integer_attribute(value.watts * 1e3));
}

}  // namespace slamperf::power
