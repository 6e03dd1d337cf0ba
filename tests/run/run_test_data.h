// Inputs shared by the runner's tests: a small generated RGB-D sequence (with ground truth),
// made once per test binary, and helpers to read the result files.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/test_support.h"

namespace slamperf::test {

// 12 frames of 64x48 RGB-D at 30 Hz with ground truth, uncompressed.
const std::filesystem::path& rgbd_sequence();
// 150 frames of 32x24, the same way: for result files that outgrow a limit.
const std::filesystem::path& long_rgbd_sequence();
// The same with stereo grey cameras cam0 and cam1 added (sensors rgb, depth, cam0, cam1).
const std::filesystem::path& stereo_sequence();
// Path of a built test plugin (lib<name>.so in SLAMPERF_PLUGIN_PATH).
std::filesystem::path test_plugin(const std::string& name);

// `slamperf run -i <input> -o <out> <args>`.
CommandResult run_on(const std::filesystem::path& input, const TempDir& out, const std::string& args);

nlohmann::json read_json(const std::filesystem::path& path);

// A CSV result file read back as text cells (frames.csv, <alias>.phases.csv, frame_energy.csv).
struct FrameTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // -1 if absent
};
// Fails the calling test (throws std::runtime_error naming the file and line) on a torn row
// or bad quoting.
FrameTable read_frames(const std::filesystem::path& path);
// Rows of frames.csv belonging to one algorithm.
size_t rows_of(const FrameTable& table, const std::string& alias);
// Waits (up to 20 s) until <dir>/frames.csv has at least `rows` data rows; returns the count seen.
size_t wait_for_rows(const std::filesystem::path& dir, size_t rows);
// The summary.json block of one alias.
nlohmann::json algorithm_block(const nlohmann::json& summary, const std::string& alias);

}  // namespace slamperf::test
