// One `slamperf run`: opens the input, validates the plan, runs every algorithm isolated one
// after another, and writes the result files (docs/results-format.md).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runner/common/output_dir.h"
#include "runner/run/algorithm_spec.h"
#include "runner/run/measurement.h"

namespace slamperf::run {

struct RunRequest {
  std::filesystem::path input;
  std::vector<std::string> algorithms;  // -a arguments
  std::vector<std::string> params;      // -p arguments
  std::vector<std::string> sensors;     // --sensors arguments
  std::optional<int64_t> frames;
  int64_t start = 0;
  LoopOptions loop;
  bool log_frames = false;
  bool progress = false;
  std::filesystem::path output_dir;
  bool overwrite = false;  // --overwrite: replace an earlier run's output_dir (common/output_dir.h)
  std::vector<std::string> command_line;
  nlohmann::json options_json;  // as given, for the manifest
};

// summary.json's format version (docs/results-format.md).
inline constexpr int kSummarySchemaVersion = 4;
// manifest.json's format version.
inline constexpr int kManifestSchemaVersion = 2;

// What `slamperf run` writes, for check_output_dir: a folder with manifest.json or summary.json.
OutputDirKind run_output_kind();

// Returns the exit status: 0 all completed, 3 when an algorithm failed, crashed, timed out or
// was skipped (no sensor set of it on the dataset),
// 1 when a result file could not be written (summary.json then says "failed" with the reason,
// or stderr says that it could not be written either), 128 + signal when stopped.
// Throws UserError / UsageError for anything wrong before the first algorithm runs, and for a
// failure after (summary.json then says "failed" with the reason).
int execute_run(const RunRequest& request, std::vector<std::unique_ptr<Measurement>> measurements);

// slamperf's folder in the user's cache: $XDG_CACHE_HOME/slamperf or ~/.cache/slamperf;
// empty when neither variable is set.
std::filesystem::path user_cache_dir();

// Names, sizes and modification times of every file below `dir`, hashed: cheap, and changes
// whenever a file is replaced, added or removed (the cache key of a dataset directory).
std::string directory_content_key(const std::filesystem::path& dir);

// The container to run from: `input` itself, or for a dataset directory a converted copy in
// the cache (user_cache_dir(), else <output_dir>/cache), keyed by directory_content_key()
// and converted there once; for a directory, `provenance` records the source and the cache
// file.
std::filesystem::path resolve_input(const std::filesystem::path& input, const std::filesystem::path& output_dir,
                                    nlohmann::json& provenance);

}  // namespace slamperf::run
