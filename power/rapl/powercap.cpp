// Intel RAPL through powercap: /sys/class/powercap/intel-rapl:N[:M]/{name,energy_uj,
// max_energy_range_uj}. energy_uj is a counter that wraps at max_energy_range_uj and is
// root-only since CVE-2020-8694.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>

#include "power/sensor/discovery.h"

namespace slamperf::power {

namespace fs = std::filesystem;

int find_powercap(const fs::path& root, const SensorRule& rule, bool open,
                  std::vector<RailSensor>& out, std::string& why) {
  const fs::path base = under_root(root, "/sys/class/powercap");
  int n = 0;
  for (const auto& zone : sorted_entries(base)) {
    const std::string id = zone.filename().string();  // intel-rapl:0 or intel-rapl:0:1
    if (id.rfind("intel-rapl:", 0) != 0) continue;
    auto name = read_attribute(zone / "name");
    if (!name) continue;
    std::string rail = *name;
    std::string parent;
    auto colon = id.find(':', std::string("intel-rapl:").size());
    if (colon != std::string::npos) {  // sub-zone: named after its package
      auto pkg = read_attribute(base / id.substr(0, colon) / "name");
      parent = pkg ? *pkg : id.substr(0, colon);
      rail = parent + "/" + *name;
    }
    if (!rule.rail.empty() && rule.rail != rail) continue;
    const fs::path counter = zone / "energy_uj";
    int probe = ::open(counter.c_str(), O_RDONLY | O_CLOEXEC);
    if (probe < 0) {
      why = relative_to_root(root, counter) + ": " + std::strerror(errno) +
            (errno == EACCES ? " (energy_uj is root-only since Linux 5.10/CVE-2020-8694)" : "");
      continue;
    }
    ::close(probe);
    RailSensor s;
    s.rail = rail;
    s.driver = "powercap";
    s.location = relative_to_root(root, zone);
    s.parent = parent;
    s.kind = ReadingKind::energy_j;
    s.reconstruction = Reconstruction::counter;
    s.period_s = rule.period_s > 0 ? rule.period_s : 0.001;  // RAPL updates about every 1 ms
    auto range = read_number(zone / "max_energy_range_uj");
    s.wrap_range = range ? *range * 1e-6 : 0;
    if (open) {
      std::vector<HeldFile> files;
      files.emplace_back(counter);
      s.reader = std::make_unique<SysfsRailReader>(std::move(files), 1e-6);  // uJ -> J
    }
    out.push_back(std::move(s));
    ++n;
  }
  if (n == 0 && why.empty()) why = "no /sys/class/powercap/intel-rapl:* zones";
  return n;
}

void publish_powercap(const fs::path& dir, const std::string&, const SimulatedValue& value) {
  rewrite_attribute(dir / "energy_uj", integer_attribute(value.energy_uj));
}

}  // namespace slamperf::power
