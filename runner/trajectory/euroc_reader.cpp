// EuRoC csv (state_groundtruth_estimate0/data.csv and the like): t[ns], p x y z, q w x y z, then
// any further columns (velocities, biases) ignored. '#' header lines are skipped.
#include <string>
#include <vector>

#include "runner/trajectory/pose_checks.h"
#include "runner/trajectory/text_lines.h"
#include "runner/trajectory/trajectory_io.h"

namespace slamperf {

Trajectory read_euroc(const std::filesystem::path& path) {
  const std::string text = detail::read_text_file(path);
  detail::TextLines lines(path, text);
  Trajectory trajectory;
  std::vector<std::string_view> f;
  std::string_view line;
  while (lines.next(line)) {
    if (detail::is_blank_or_comment(line)) continue;
    lines.split(line, ", \t", f);
    if (f.size() < 8)
      lines.fail("expected at least 8 columns 't[ns],px,py,pz,qw,qx,qy,qz', found " +
                 std::to_string(f.size()));
    const int64_t stamp = lines.to_int64(f[0], "timestamp [ns]");
    double v[7];
    static const char* const names[7] = {"px", "py", "pz", "qw", "qx", "qy", "qz"};
    for (int k = 0; k < 7; ++k) v[k] = lines.to_double(f[k + 1], names[k]);
    trajectory.push_back(
        stamp, detail::pose_from_quaternion(lines, v[0], v[1], v[2], v[3], v[4], v[5], v[6]));
    trajectory.source_lines.push_back(lines.line_number());
  }
  return trajectory;
}

}  // namespace slamperf
