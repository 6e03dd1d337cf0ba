// Reading and writing trajectory files.
//
// Malformed input throws slamperf::UserError "<file>:<line>: <reason>" (wrong field count,
// non-numeric or NaN/inf value, zero quaternion, non-rigid rotation block). Quaternions are
// normalised. TUM stamps are parsed from the decimal text to int64 ns exactly.
#pragma once
#include <filesystem>

#include "runner/trajectory/trajectory.h"
#include "runner/trajectory/trajectory_format.h"

namespace slamperf {

Trajectory read_trajectory(const std::filesystem::path& path, TrajectoryFormat format);
// Guesses the format (guess_trajectory_format) and reads it.
Trajectory read_trajectory(const std::filesystem::path& path);

Trajectory read_tum(const std::filesystem::path& path);
// 12-value rows get stamps 0..N-1; 13-value rows take the leading frame index (must increase).
Trajectory read_kitti(const std::filesystem::path& path);
Trajectory read_euroc(const std::filesystem::path& path);
// Stamps are the first metadata integer of each pose (the frame index).
Trajectory read_redwood_log(const std::filesystem::path& path);

// Empty when the stamps increase strictly; else one line for the user naming the first pose
// whose stamp is not after the previous one ("<file>:<line>: timestamp ... (line ...)") and how
// many such poses there are. Readers accept such files (association sorts nothing), so a
// command warns with it.
std::string stamp_order_warning(const Trajectory& trajectory, const std::filesystem::path& path);

// TUM text: stamps in seconds with 9 decimals (exact ns), positions and quaternion with 9
// decimals (sub-nanometre).
// A FrameIndex trajectory is written with the index as seconds. Throws UserError on I/O failure.
void write_tum(const std::filesystem::path& path, const Trajectory& trajectory);
// KITTI 12-value rows (no stamps), full double precision.
void write_kitti(const std::filesystem::path& path, const Trajectory& trajectory);

}  // namespace slamperf
