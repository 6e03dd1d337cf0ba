// `slamperf convert iclnuim`: the TUM-compatible ICL-NUIM release (rgb/, depth/,
// associations.txt, one *.gt.freiburg) to a container.
//
// ICL-NUIM's conventions, and what the converter does about them:
// - Timestamps: associations.txt and *.gt.freiburg use the frame index; a frame's timestamp is
//   index / options.iclnuim_frame_rate_hz (30 Hz), rounded to the nanosecond, for both.
// - Intrinsics: ICL-NUIM renders with fx = 481.2, fy = -480 (cx 319.5, cy 239.5, 640x480, no
//   distortion): its camera frame has y pointing up, mirrored against the usual x-right,
//   y-down, z-forward frame. The container stores fy = +480 and mirrors the world instead:
//   every ground-truth pose T becomes F·T·F with F = diag(1, -1, 1), i.e. t = (tx, -ty, tz)
//   and q = (-qx, qy, -qz, qw), and every --ply vertex becomes (x, -y, z). A pixel then
//   back-projects with the stored intrinsics and pose onto the (mirrored) model exactly as
//   it did with the original ones (tested). Images are not modified.
// - Depth: PNG z-depth, 5000 units per metre.
#pragma once

#include <filesystem>

#include <Eigen/Geometry>

#include "runner/convert/convert_options.h"

namespace slamperf::convert {

ConvertSummary convert_iclnuim(const std::filesystem::path& dir, const std::filesystem::path& out,
                               const ConvertOptions& options);

// F·T·F with F = diag(1, -1, 1): an ICL-NUIM (fy < 0) pose in the fy > 0 convention.
Eigen::Isometry3d iclnuim_to_positive_fy(const Eigen::Isometry3d& pose);

// ICL-NUIM intrinsics as published (fy negative).
inline constexpr double kIclFx = 481.2, kIclFy = -480.0, kIclCx = 319.5, kIclCy = 239.5;

}  // namespace slamperf::convert
