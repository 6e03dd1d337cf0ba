#include "runner/run/host_info.h"

#include <sys/utsname.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace slamperf::run {
namespace {

std::string first_line(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    // x86: "model name"; ARM: "Hardware" / "Model" / "CPU part".
    for (const char* key : {"model name", "Hardware", "Model"}) {
      if (line.rfind(key, 0) == 0) {
        size_t colon = line.find(':');
        if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
      }
    }
  }
  return "unknown";
}

}  // namespace

nlohmann::json host_info() {
  nlohmann::json j;
  utsname u{};
  if (uname(&u) == 0) {
    j["hostname"] = u.nodename;
    j["kernel"] = std::string(u.sysname) + " " + u.release + " " + u.machine;
    j["kernel_version"] = u.version;
  }
  j["cpu_model"] = cpu_model();
  j["cpus_online"] = sysconf(_SC_NPROCESSORS_ONLN);
  j["memory_bytes"] = static_cast<int64_t>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGESIZE);
  std::map<std::string, std::vector<int>> governors;
  long n = sysconf(_SC_NPROCESSORS_CONF);
  for (int cpu = 0; cpu < n; ++cpu) {
    auto base = std::filesystem::path("/sys/devices/system/cpu") / ("cpu" + std::to_string(cpu)) / "cpufreq";
    std::string g = first_line(base / "scaling_governor");
    governors[g.empty() ? "unavailable" : g].push_back(cpu);
  }
  j["governors"] = governors;
  return j;
}

}  // namespace slamperf::run
