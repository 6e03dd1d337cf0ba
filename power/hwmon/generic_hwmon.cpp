// Any hwmon chip with power or energy attributes (generic Linux hosts):
// /sys/class/hwmon/hwmonN/{name,powerK_input (uW),energyK_input (uJ, cumulative),*_label}.
#include <regex>

#include "power/sensor/discovery.h"

namespace slamperf::power {

namespace fs = std::filesystem;

int find_hwmon(const fs::path& root, const SensorRule& rule, bool open,
               std::vector<RailSensor>& out, std::string& why) {
  static const std::regex attribute(R"((power|energy)(\d+)_input)");
  int n = 0;
  for (const auto& hw : sorted_entries(under_root(root, "/sys/class/hwmon"))) {
    auto chip = read_attribute(hw / "name");
    if (!chip) continue;
    for (const auto& file : sorted_entries(hw)) {
      std::smatch m;
      const std::string fname = file.filename().string();
      if (!std::regex_match(fname, m, attribute)) continue;
      const bool energy = m[1] == "energy";
      auto label = read_attribute(hw / (m[1].str() + m[2].str() + "_label"));
      std::string rail = *chip + ":" + (label ? *label : m[1].str() + m[2].str());
      if (!rule.rail.empty() && rule.rail != rail) continue;
      RailSensor s;
      s.rail = rail;
      s.driver = "hwmon";
      s.location = relative_to_root(root, hw);
      s.parent = rule.parent;
      s.kind = energy ? ReadingKind::energy_j : ReadingKind::power_w;
      s.reconstruction = energy ? Reconstruction::counter : Reconstruction::held_backward;
      auto interval_ms = read_number(hw / "update_interval");
      s.period_s = interval_ms ? *interval_ms * 1e-3 : (rule.period_s > 0 ? rule.period_s : 0.1);
      if (open) {
        std::vector<HeldFile> files;
        files.emplace_back(file);
        s.reader = std::make_unique<SysfsRailReader>(std::move(files), 1e-6);
      }
      out.push_back(std::move(s));
      ++n;
    }
  }
  if (n == 0) why = "no /sys/class/hwmon/*/power*_input or energy*_input";
  return n;
}

}  // namespace slamperf::power
