#include "power/gpumem/nvmap.h"

#include <regex>
#include <sstream>

#include "power/sysfs/sysfs_file.h"

namespace slamperf::power {

namespace {

int64_t to_bytes(const std::string& number, const std::string& unit) {
  const int64_t v = std::stoll(number);
  if (unit == "K" || unit == "k") return v * 1024;
  if (unit == "M" || unit == "m") return v * 1024 * 1024;
  if (unit == "G" || unit == "g") return v * 1024 * 1024 * 1024;
  return v;
}

}  // namespace

std::optional<NvmapUsage> parse_nvmap_maps(const std::string& text, int pid) {
  static const std::regex user(R"(\s*user\s+(\S+)\s+(\d+)\s+(\d+)([KMGkmg]?)\s*)");
  static const std::regex total(R"(\s*total\s+(\d+)([KMGkmg]?)\s*)");
  NvmapUsage u;
  bool saw_total = false;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_match(line, m, user)) {
      if (std::stoi(m[2]) == pid) u.process_bytes += to_bytes(m[3], m[4]);
    } else if (std::regex_match(line, m, total)) {
      u.total_bytes = to_bytes(m[1], m[2]);
      saw_total = true;
    }
  }
  if (!saw_total) return std::nullopt;
  return u;
}

std::optional<NvmapUsage> read_nvmap(const std::filesystem::path& root, int pid) {
  auto text = read_attribute(under_root(root, "/sys/kernel/debug/nvmap/iovmm/maps"));
  if (!text) return std::nullopt;
  return parse_nvmap_maps(*text, pid);
}

}  // namespace slamperf::power
