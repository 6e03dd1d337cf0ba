#include "run/json_file.h"

#include <ctime>

#include "common/checked_file.h"

namespace slamperf::run {

void write_json_atomic(const std::filesystem::path& path, const nlohmann::json& value) {
  // Paths and -p values are bytes: invalid UTF-8 is written as U+FFFD rather than throwing
  // (docs/results-format.md, "Strings").
  write_file_atomic(path, value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + '\n');
}

std::string utc_now_iso8601() {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace slamperf::run
