// The folder a command writes its results into (run, report, remote's pull, explore trials).
// A missing or empty folder is used as it is. An existing non-empty one is refused, so that two
// runs never mix their files, unless the user passes --overwrite; then it is replaced whole,
// but only when it looks like a folder of that kind (its marker file is there), so that a typo
// in -o never deletes a user's own folder.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace slamperf {

struct OutputDirKind {
  std::string option = "-o";  // how the user names the folder, for messages
  std::string made_by;        // "slamperf run"
  std::string markers;        // "manifest.json or summary.json": what looks_ours looks for
  std::function<bool(const std::filesystem::path& dir)> looks_ours;
};

// A kind recognised by any of `files` being a regular file in the folder.
OutputDirKind output_kind_marked_by(std::string made_by, std::vector<std::string> files);

// Checks `dir` before anything is written; throws UsageError (exit 2, one line naming dir) when
// it is an empty string, not a folder, a non-empty folder without --overwrite, a non-empty
// folder of another kind, or a folder holding one of `inputs` (replacing it would delete them).
// Returns true when the folder has earlier contents that replace_output_dir will remove.
bool check_output_dir(const std::filesystem::path& dir, bool overwrite, const OutputDirKind& kind,
                      const std::vector<std::filesystem::path>& inputs = {});

// Makes `dir` an empty, existing folder: removes every entry in it except those named in `keep`
// (the folder itself stays: it may be a mount point or a symlink). Call after check_output_dir,
// right before the first write. Throws UserError naming what could not be removed or created.
void replace_output_dir(const std::filesystem::path& dir, const std::vector<std::string>& keep = {});

}  // namespace slamperf
