// Trajectory file formats and how to name or guess them.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace slamperf {

enum class TrajectoryFormat {
  Tum,         // `t tx ty tz qx qy qz qw`, t in seconds (decimal text)
  Kitti,       // 12 values per line (3x4 row-major), or 13 with a leading frame index
  Euroc,       // csv: t[ns], px, py, pz, qw, qx, qy, qz[, more columns ignored]
  RedwoodLog,  // Open3D/Redwood `.log`: "i j k" metadata line + 4 lines of the 4x4 pose
};

// "tum", "kitti", "euroc", "log" (also "redwood"). Throws UsageError listing the valid names.
TrajectoryFormat parse_trajectory_format(std::string_view name);
const char* trajectory_format_name(TrajectoryFormat format);

// From the extension (.csv → euroc, .log → redwood) and, for .txt and others, the first data
// line (8 fields → tum, 12/13 → kitti). Throws UserError naming the file when undecidable.
TrajectoryFormat guess_trajectory_format(const std::filesystem::path& path);

}  // namespace slamperf
