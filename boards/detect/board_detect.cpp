#include "boards/detect/board_detect.h"

#include <algorithm>
#include <cctype>
#include <regex>
#include <sstream>

#include "power/sysfs/sysfs_file.h"
#include "runner/common/error.h"

namespace slamperf::boards {

namespace fs = std::filesystem;
using power::read_attribute;
using power::read_number;
using power::under_root;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Longest matching pattern wins, so "Jetson Orin Nano" beats "Jetson Nano"-like overlaps.
const BoardProfile* match_model(const std::string& model, std::string& pattern) {
  const BoardProfile* best = nullptr;
  size_t best_len = 0;
  const std::string m = lower(model);
  for (const auto& p : builtin_profiles())
    for (const auto& pat : p.device_tree_models)
      if (m.find(lower(pat)) != std::string::npos && pat.size() > best_len) {
        best = &p;
        best_len = pat.size();
        pattern = pat;
      }
  return best;
}

const BoardProfile& fallback_profile() {
  for (const auto& p : builtin_profiles())
    if (p.fallback) return p;
  throw UserError("no fallback board profile (linux-host) built in");
}

}  // namespace

std::string device_tree_model(const fs::path& root) {
  for (const char* p : {"/proc/device-tree/model", "/sys/firmware/devicetree/base/model"}) {
    auto text = read_attribute(under_root(root, p));
    if (text) return text->c_str();  // stops at the first NUL
  }
  return "";
}

std::vector<size_t> scope_indices(const BoardProfile& profile,
                                  const std::vector<power::RailSensor>& sensors,
                                  std::vector<std::string>* missing) {
  std::vector<size_t> out;
  if (profile.scope_rails.empty()) {
    for (size_t i = 0; i < sensors.size(); ++i)
      if (sensors[i].parent.empty() && sensors[i].rail != "psys") out.push_back(i);
    return out;
  }
  for (const auto& name : profile.scope_rails) {
    auto it = std::find_if(sensors.begin(), sensors.end(), [&](auto& s) { return s.rail == name; });
    if (it != sensors.end()) out.push_back(static_cast<size_t>(it - sensors.begin()));
    else if (missing) missing->push_back(name);
  }
  return out;
}

std::vector<CpuState> read_cpu_states(const fs::path& root) {
  std::vector<CpuState> out;
  static const std::regex cpu_dir(R"(cpu(\d+))");
  for (const auto& dir : power::sorted_entries(under_root(root, "/sys/devices/system/cpu"))) {
    std::smatch m;
    const std::string name = dir.filename().string();
    if (!std::regex_match(name, m, cpu_dir)) continue;
    CpuState s;
    s.cpu = std::stoi(m[1]);
    if (auto g = read_attribute(dir / "cpufreq/scaling_governor")) s.governor = *g;
    if (auto v = read_number(dir / "cpufreq/scaling_cur_freq")) s.cur_khz = static_cast<long>(*v);
    if (auto v = read_number(dir / "cpufreq/cpuinfo_min_freq")) s.min_khz = static_cast<long>(*v);
    if (auto v = read_number(dir / "cpufreq/cpuinfo_max_freq")) s.max_khz = static_cast<long>(*v);
    if (auto v = read_number(dir / "cpu_capacity")) s.capacity = static_cast<int>(*v);
    out.push_back(s);
  }
  std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.cpu < b.cpu; });
  return out;
}

std::vector<Temperature> read_temperatures(const fs::path& root) {
  std::vector<Temperature> out;
  for (const auto& zone : power::sorted_entries(under_root(root, "/sys/class/thermal"))) {
    if (zone.filename().string().rfind("thermal_zone", 0) != 0) continue;
    auto type = read_attribute(zone / "type");
    auto temp = read_number(zone / "temp");
    if (type && temp) out.push_back({*type, *temp / 1000.0});
  }
  // Hardkernel 3.10: one file, "sensorN : <milli-degC>" per line.
  if (auto tmu = read_attribute(under_root(root, "/sys/devices/10060000.tmu/temp"))) {
    std::istringstream lines(*tmu);
    std::string line;
    static const std::regex sensor(R"(\s*(sensor\d+)\s*:\s*(\d+)\s*)");
    while (std::getline(lines, line)) {
      std::smatch m;
      if (std::regex_match(line, m, sensor)) out.push_back({"tmu " + m[1].str(), std::stod(m[2]) / 1000.0});
    }
  }
  return out;
}

Detection detect_board(const fs::path& root, const std::string& board, bool open_readers) {
  if (!fs::is_directory(root)) throw UserError("--sysfs-root " + root.string() + ": not a directory");
  Detection d;
  d.model = device_tree_model(root);
  if (board != "auto") {
    d.profile = &find_profile(board);
    d.reason = "chosen with --board";
  } else if (d.model.empty()) {
    d.profile = &fallback_profile();
    d.reason = "no device-tree model: generic Linux host";
  } else {
    std::string pattern;
    d.profile = match_model(d.model, pattern);
    if (d.profile) {
      d.reason = "device-tree model matches \"" + pattern + "\"";
    } else {
      d.profile = &fallback_profile();
      d.reason = "device-tree model \"" + d.model + "\" matches no profile: generic Linux host";
    }
  }
  d.sensors = power::discover_sensors(root, d.profile->sensor_rules(), open_readers);
  if (board == "auto" && d.sensors.sensors.empty() && !d.profile->without_sensors.empty()) {
    const std::string from = d.profile->name;
    d.profile = &find_profile(d.profile->without_sensors);
    d.reason += ", but no " + from + " sensor answers: " + d.profile->name +
                " (or an XU3-Lite, which vendor kernels boot with the same device tree)";
    d.sensors = power::discover_sensors(root, d.profile->sensor_rules(), open_readers);
  }
  d.cpus = read_cpu_states(root);
  d.temperatures = read_temperatures(root);
  return d;
}

}  // namespace slamperf::boards
