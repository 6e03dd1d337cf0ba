// Format dispatch and the writers.
#include "runner/trajectory/trajectory_io.h"

#include <Eigen/Geometry>
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <memory>

#include "runner/common/error.h"

namespace slamperf {

Trajectory read_trajectory(const std::filesystem::path& path, TrajectoryFormat format) {
  switch (format) {
    case TrajectoryFormat::Tum: return read_tum(path);
    case TrajectoryFormat::Kitti: return read_kitti(path);
    case TrajectoryFormat::Euroc: return read_euroc(path);
    case TrajectoryFormat::RedwoodLog: return read_redwood_log(path);
  }
  throw UsageError("unsupported trajectory format");
}

Trajectory read_trajectory(const std::filesystem::path& path) {
  return read_trajectory(path, guess_trajectory_format(path));
}

std::string stamp_order_warning(const Trajectory& trajectory, const std::filesystem::path& path) {
  const auto& stamps = trajectory.stamps_ns;
  const bool have_lines = trajectory.source_lines.size() == stamps.size();
  size_t first = 0, count = 0;
  for (size_t i = 1; i < stamps.size(); ++i)
    if (stamps[i] <= stamps[i - 1] && count++ == 0) first = i;
  if (count == 0) return {};
  const auto place = [&](size_t i) {
    return have_lines ? "line " + std::to_string(trajectory.source_lines[i]) : "pose " + std::to_string(i + 1);
  };
  std::string text = path.string() +
                     (have_lines ? ":" + std::to_string(trajectory.source_lines[first]) : ": " + place(first)) +
                     ": timestamp " + std::to_string(stamps[first]) + " ns is not after the previous one (" +
                     place(first - 1) + ")";
  if (count > 1) text += "; " + std::to_string(count) + " poses out of order in all";
  return text + "; the metrics assume time order";
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File open_for_writing(const std::filesystem::path& path) {
  File file(std::fopen(path.c_str(), "w"));
  if (!file) throw UserError(path.string() + ": cannot create: " + std::strerror(errno));
  return file;
}

void close_checked(File file, const std::filesystem::path& path) {
  const bool ok = std::ferror(file.get()) == 0;
  if (std::fclose(file.release()) != 0 || !ok)
    throw UserError(path.string() + ": write failed: " + std::strerror(errno));
}

}  // namespace

void write_tum(const std::filesystem::path& path, const Trajectory& trajectory) {
  File file = open_for_writing(path);
  std::fprintf(file.get(), "# timestamp tx ty tz qx qy qz qw\n");
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    int64_t stamp = trajectory.stamps_ns[i];
    if (trajectory.stamp_kind == StampKind::FrameIndex) stamp *= 1'000'000'000;
    const char* sign = stamp < 0 ? "-" : "";
    const uint64_t magnitude = stamp < 0 ? uint64_t(0) - uint64_t(stamp) : uint64_t(stamp);
    const Eigen::Isometry3d& pose = trajectory.poses[i];
    const Eigen::Quaterniond q(pose.rotation());
    const Eigen::Vector3d t = pose.translation();
    std::fprintf(file.get(), "%s%" PRIu64 ".%09" PRIu64 " %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n",
                 sign, magnitude / 1'000'000'000, magnitude % 1'000'000'000, t.x(), t.y(), t.z(),
                 q.x(), q.y(), q.z(), q.w());
  }
  close_checked(std::move(file), path);
}

void write_kitti(const std::filesystem::path& path, const Trajectory& trajectory) {
  File file = open_for_writing(path);
  for (const auto& pose : trajectory.poses) {
    const Eigen::Matrix4d& m = pose.matrix();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        std::fprintf(file.get(), (r == 2 && c == 3) ? "%.17g\n" : "%.17g ", m(r, c));
  }
  close_checked(std::move(file), path);
}

}  // namespace slamperf
