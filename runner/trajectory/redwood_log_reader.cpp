// Redwood / Open3D camera trajectory `.log`: per pose a metadata line of 3 integers (the first
// is the frame index) followed by 4 lines holding the 4x4 camera-to-world matrix.
#include <string>
#include <vector>

#include "runner/trajectory/pose_checks.h"
#include "runner/trajectory/text_lines.h"
#include "runner/trajectory/trajectory_io.h"

namespace slamperf {

Trajectory read_redwood_log(const std::filesystem::path& path) {
  const std::string text = detail::read_text_file(path);
  detail::TextLines lines(path, text);
  Trajectory trajectory;
  trajectory.stamp_kind = StampKind::FrameIndex;
  std::vector<std::string_view> f;
  std::string_view line;
  auto next_data_line = [&](const char* expected) {
    while (lines.next(line))
      if (!detail::is_blank_or_comment(line)) return;
    lines.fail(std::string("file ends where ") + expected + " was expected");
  };
  while (lines.next(line)) {
    if (detail::is_blank_or_comment(line)) continue;
    lines.split(line, " \t", f);
    if (f.size() != 3)
      lines.fail("expected a metadata line of 3 integers, found " + std::to_string(f.size()) +
                 " fields");
    const int64_t index = lines.to_int64(f[0], "frame index");
    for (int k = 1; k < 3; ++k) lines.to_int64(f[k], "metadata value");
    if (!trajectory.empty() && index <= trajectory.stamps_ns.back())
      lines.fail("frame index " + std::to_string(index) + " does not increase");
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r) {
      next_data_line("a matrix row");
      lines.split(line, " \t", f);
      if (f.size() != 4)
        lines.fail("expected 4 values in matrix row " + std::to_string(r + 1) + ", found " +
                   std::to_string(f.size()));
      for (int c = 0; c < 4; ++c) m(r, c) = lines.to_double(f[c], "matrix value");
    }
    if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) lines.fail("last matrix row is not 0 0 0 1");
    trajectory.push_back(index, detail::pose_from_matrix(lines, m.topRows<3>()));
  }
  return trajectory;
}

}  // namespace slamperf
