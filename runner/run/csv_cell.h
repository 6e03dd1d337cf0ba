// CSV cells of the result files (RFC 4180).
#pragma once

#include <string>

namespace slamperf::run {

// Appends `cell` to `line`, quoted per RFC 4180 when it contains , " or a line break.
void append_csv_cell(std::string& line, const std::string& cell);

}  // namespace slamperf::run
