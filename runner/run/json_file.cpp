#include "runner/run/json_file.h"

#include <ctime>

#include "runner/common/checked_file.h"
#include "runner/common/printable.h"

namespace slamperf::run {

void write_json_atomic(const std::filesystem::path& path, const nlohmann::json& value) {
  // Paths and -p values are bytes: a string that is not UTF-8 is recorded with its bytes
  // escaped (docs/results-format.md, "Strings that are not UTF-8") instead of failing the dump.
  nlohmann::json escaped = value;
  escape_invalid_utf8(escaped);
  write_file_atomic(path, escaped.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + '\n');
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
