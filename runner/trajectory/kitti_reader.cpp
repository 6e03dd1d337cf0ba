// KITTI odometry poses: 12 values (3x4 row-major) per line, frame = line index; or 13 values
// with a leading frame index (the kitti-odom-eval variant), which must increase strictly.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "runner/trajectory/pose_checks.h"
#include "runner/trajectory/text_lines.h"
#include "runner/trajectory/trajectory_io.h"

namespace slamperf {

Trajectory read_kitti(const std::filesystem::path& path) {
  const std::string text = detail::read_text_file(path);
  detail::TextLines lines(path, text);
  Trajectory trajectory;
  trajectory.stamp_kind = StampKind::FrameIndex;
  const auto rows = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  trajectory.stamps_ns.reserve(rows);
  trajectory.poses.reserve(rows);
  std::vector<std::string_view> f;
  std::string_view line;
  std::size_t columns = 0;  // fixed by the first data line
  while (lines.next(line)) {
    if (detail::is_blank_or_comment(line)) continue;
    lines.split(line, " \t", f);
    if (columns == 0) {
      if (f.size() != 12 && f.size() != 13)
        lines.fail("expected 12 values (3x4 pose) or 13 (frame index + 3x4 pose), found " +
                   std::to_string(f.size()));
      columns = f.size();
    } else if (f.size() != columns) {
      lines.fail("expected " + std::to_string(columns) + " values like the first line, found " +
                 std::to_string(f.size()));
    }
    const std::size_t first = columns - 12;
    int64_t index = static_cast<int64_t>(trajectory.size());
    if (first == 1) {
      // The index is written as an integer or as a float ("12.0") by numpy-based tools.
      const double value = lines.to_double(f[0], "frame index");
      if (std::fabs(value) >= 9.2e18) lines.fail("frame index '" + std::string(f[0]) + "' is out of range");
      index = static_cast<int64_t>(value);
      if (static_cast<double>(index) != value || index < 0)
        lines.fail("frame index '" + std::string(f[0]) + "' is not a non-negative integer");
      if (!trajectory.empty() && index <= trajectory.stamps_ns.back())
        lines.fail("frame index " + std::to_string(index) + " does not increase");
    }
    Eigen::Matrix<double, 3, 4> m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = lines.to_double(f[first + r * 4 + c], "pose value");
    trajectory.push_back(index, detail::pose_from_matrix(lines, m));
  }
  return trajectory;
}

}  // namespace slamperf
