#include "runner/trajectory/trajectory_format.h"

#include <optional>
#include <string>
#include <vector>

#include "runner/common/error.h"
#include "runner/trajectory/text_lines.h"

namespace slamperf {

TrajectoryFormat parse_trajectory_format(std::string_view name) {
  if (name == "tum") return TrajectoryFormat::Tum;
  if (name == "kitti") return TrajectoryFormat::Kitti;
  if (name == "euroc") return TrajectoryFormat::Euroc;
  if (name == "log" || name == "redwood") return TrajectoryFormat::RedwoodLog;
  throw UsageError("unknown trajectory format '" + std::string(name) +
                   "' (valid: tum, kitti, euroc, log)");
}

const char* trajectory_format_name(TrajectoryFormat format) {
  switch (format) {
    case TrajectoryFormat::Tum: return "tum";
    case TrajectoryFormat::Kitti: return "kitti";
    case TrajectoryFormat::Euroc: return "euroc";
    case TrajectoryFormat::RedwoodLog: return "log";
  }
  return "?";
}

namespace {

// The format of the file's first data line; nullopt when `text` has none.
std::optional<TrajectoryFormat> format_of_first_data_line(const std::filesystem::path& path, const std::string& text) {
  detail::TextLines lines(path, text);
  std::string_view line;
  std::vector<std::string_view> fields;
  while (lines.next(line)) {
    if (detail::is_blank_or_comment(line)) continue;
    if (line.find(',') != std::string_view::npos) {
      lines.split(line, ", \t", fields);
      if (fields.size() >= 8) return TrajectoryFormat::Euroc;
    }
    lines.split(line, " \t", fields);
    if (fields.size() == 8) return TrajectoryFormat::Tum;
    if (fields.size() == 12 || fields.size() == 13) return TrajectoryFormat::Kitti;
    lines.fail("cannot guess the trajectory format from " + std::to_string(fields.size()) +
               " fields (8: tum, 12/13: kitti, csv: euroc); give it explicitly");
  }
  return std::nullopt;
}

}  // namespace

TrajectoryFormat guess_trajectory_format(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".csv") return TrajectoryFormat::Euroc;
  if (ext == ".log") return TrajectoryFormat::RedwoodLog;
  if (ext == ".tum") return TrajectoryFormat::Tum;
  // The first data line decides: a long file is not read here in full (its reader does that).
  const std::string head = detail::read_text_head(path, 64 * 1024);
  if (auto format = format_of_first_data_line(path, head)) return *format;
  std::error_code ec;
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > head.size())
    if (auto format = format_of_first_data_line(path, detail::read_text_file(path))) return *format;
  throw UserError(path.string() + ": no trajectory data (file is empty or only comments)");
}

}  // namespace slamperf
