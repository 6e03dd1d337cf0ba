#include "power/sensor/discovery.h"

#include <algorithm>
#include <set>

#include "runner/common/error.h"

namespace slamperf::power {

namespace fs = std::filesystem;

int i2c_address_of(const std::string& dirname) {
  // "3-0040": bus digits, '-', four hex digits.
  auto dash = dirname.find('-');
  if (dash == std::string::npos || dash == 0 || dirname.size() != dash + 5) return -1;
  for (size_t i = 0; i < dash; ++i)
    if (dirname[i] < '0' || dirname[i] > '9') return -1;
  try {
    size_t used = 0;
    int a = std::stoi(dirname.substr(dash + 1), &used, 16);
    return used == 4 ? a : -1;
  } catch (const std::exception&) {
    return -1;
  }
}

std::vector<fs::path> sorted_entries(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    out.push_back(it->path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string relative_to_root(const fs::path& root, const fs::path& p) {
  return "/" + p.lexically_relative(root).generic_string();
}

DiscoveryResult discover_sensors(const fs::path& root, const std::vector<SensorRule>& rules,
                                 bool open_readers) {
  DiscoveryResult result;
  std::set<std::string> found;
  std::vector<std::pair<std::string, std::string>> reasons;  // rail -> why (last rule tried)
  for (const auto& rule : rules) {
    if (!rule.rail.empty() && found.count(rule.rail)) continue;
    std::vector<RailSensor> got;
    std::string why;
    const SensorBackend* backend = find_sensor_backend(rule.driver);
    if (!backend) throw UserError("unknown sensor driver '" + rule.driver + "' for rail " + rule.rail);
    const int n = backend->find(root, rule, open_readers, got, why);
    if (n == 0) {
      reasons.emplace_back(rule.rail.empty() ? rule.driver : rule.rail, why);
      continue;
    }
    for (auto& s : got) {
      if (found.count(s.rail)) continue;
      found.insert(s.rail);
      result.sensors.push_back(std::move(s));
    }
  }
  std::set<std::string> reported;
  for (const auto& [rail, why] : reasons) {
    if (found.count(rail) || reported.count(rail)) continue;
    // Keep every rule's reason for the same rail on one line.
    std::string all;
    for (const auto& [r2, w2] : reasons)
      if (r2 == rail) all += (all.empty() ? "" : "; ") + w2;
    result.missing.push_back(rail + ": " + all);
    reported.insert(rail);
  }
  return result;
}

}  // namespace slamperf::power
