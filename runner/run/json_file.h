// Writing a JSON result file atomically (temporary file + rename): readers never see half.
// Throws UserError naming the file and the reason when it cannot be written (checked_file.h).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

namespace slamperf::run {

void write_json_atomic(const std::filesystem::path& path, const nlohmann::json& value);
std::string utc_now_iso8601();

}  // namespace slamperf::run
