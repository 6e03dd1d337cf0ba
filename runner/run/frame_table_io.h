// frames.csv as a FrameTable: load it back, write it atomically (temporary file + rename).
#pragma once

#include <filesystem>
#include <string>

#include "run/measurement.h"

namespace slamperf::run {

// Throws UserError naming the file and line on malformed CSV (wrong cell count, bad quoting).
FrameTable load_frame_table(const std::filesystem::path& path);
void save_frame_table_atomic(const FrameTable& table, const std::filesystem::path& path);
// Appends `cell` to `line`, quoted per RFC 4180 when it contains , " or a line break.
void append_csv_cell(std::string& line, const std::string& cell);

}  // namespace slamperf::run
