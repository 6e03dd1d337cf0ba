// Options shared by every dataset converter (`slamperf convert <format>` and the automatic
// conversion of `slamperf run -i <directory>`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "runner/dataset/container.h"

namespace slamperf::convert {

// Receives one warning line (no trailing newline), e.g. about listed-but-missing images.
using WarningSink = std::function<void(const std::string& line)>;

struct ConvertOptions {
  // Compression of image frames (RGB, grey, depth). IMU and pose frames are always raw.
  dataset::Compression image_compression = dataset::Compression::Lz4;
  int compression_level = 0;  // 0 = the codec's default
  unsigned decode_threads = 0;  // image decoding workers; 0 = one per online CPU
  // TUM: RGB-depth association rule (strictly below this difference, in seconds).
  double tum_max_diff_s = 0.02;
  // TUM: "fr1", "fr2", "fr3" or "ros" (ROS defaults, no distortion); empty = from the
  // directory name (freiburg1/2/3 or fr1/2/3), error when the name says none.
  std::string tum_camera;
  // ICL-NUIM: frames per second used to turn frame indices into timestamps.
  double iclnuim_frame_rate_hz = 30.0;
  // ICL-NUIM: optional ground-truth model (PLY), stored as the ground-truth point cloud.
  std::filesystem::path iclnuim_ply;
  // Free-form metadata added to the container (e.g. "command-line").
  std::map<std::string, std::string> metadata;
  // Where warnings go; empty = "slamperf convert: warning: <line>" on stderr.
  WarningSink warn;
};

// What a conversion wrote, for the command's summary line and for tests.
struct ConvertSummary {
  std::map<std::string, uint64_t> frames_per_sensor;  // by sensor name
  uint64_t skipped_frames = 0;  // listed in an index but missing on disk
  uint64_t image_bytes_decoded = 0;  // raw pixel bytes produced by image decoding
};

// Sends a warning to options.warn, or to stderr when it is empty.
void emit_warning(const ConvertOptions& options, const std::string& line);

}  // namespace slamperf::convert
