// TUM RGB-D trajectories: `t tx ty tz qx qy qz qw`, '#' comments.
#include <string>
#include <vector>

#include "runner/trajectory/pose_checks.h"
#include "runner/trajectory/text_lines.h"
#include "runner/trajectory/trajectory_io.h"

namespace slamperf {

Trajectory read_tum(const std::filesystem::path& path) {
  const std::string text = detail::read_text_file(path);
  detail::TextLines lines(path, text);
  Trajectory trajectory;
  std::vector<std::string_view> f;
  std::string_view line;
  while (lines.next(line)) {
    if (detail::is_blank_or_comment(line)) continue;
    lines.split(line, " \t", f);
    if (f.size() != 8)
      lines.fail("expected 8 fields 'timestamp tx ty tz qx qy qz qw', found " +
                 std::to_string(f.size()));
    const int64_t stamp = lines.seconds_to_ns(f[0], "timestamp");
    double v[7];
    static const char* const names[7] = {"tx", "ty", "tz", "qx", "qy", "qz", "qw"};
    for (int k = 0; k < 7; ++k) v[k] = lines.to_double(f[k + 1], names[k]);
    trajectory.push_back(
        stamp, detail::pose_from_quaternion(lines, v[0], v[1], v[2], v[6], v[3], v[4], v[5]));
    trajectory.source_lines.push_back(lines.line_number());
  }
  return trajectory;
}

}  // namespace slamperf
