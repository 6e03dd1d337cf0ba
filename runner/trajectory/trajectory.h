// A trajectory: poses T_world_frame (camera/body to world) with one stamp each.
//
// Stamps are int64 nanoseconds since the dataset's epoch (slamperf's unit). Formats without
// time (KITTI, Redwood .log) carry frame indices instead; `stamp_kind` says which, so
// association matches indices exactly rather than by a time tolerance.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace slamperf {

enum class StampKind {
  Nanoseconds,  // stamps_ns are times in ns (TUM, EuRoC)
  FrameIndex,   // stamps_ns are 0-based frame indices (KITTI, Redwood .log)
};

struct Trajectory {
  std::vector<int64_t> stamps_ns;
  // Eigen's aligned allocator is not needed: Isometry3d (4x4 double) has no fixed-size
  // vectorisable alignment requirement beyond 16 bytes, which std::allocator provides.
  std::vector<Eigen::Isometry3d> poses;
  StampKind stamp_kind = StampKind::Nanoseconds;
  // 1-based line of each pose in the file it was read from (empty when not read from a file),
  // for messages that name the line.
  std::vector<std::size_t> source_lines;

  std::size_t size() const { return poses.size(); }
  bool empty() const { return poses.empty(); }
  void push_back(int64_t stamp, const Eigen::Isometry3d& pose) {
    stamps_ns.push_back(stamp);
    poses.push_back(pose);
  }
};

// Stamps in float64 seconds, the unit evo compares in. Computed from the exact integer
// nanoseconds in extended precision, so each value is the double nearest to the decimal text
// evo would have parsed (TUM) — needed to reproduce evo's association pair sets.
std::vector<double> stamps_seconds(const Trajectory& trajectory);

}  // namespace slamperf
