// Realistic benchmark frames: the real TUM colour/depth pair (decoded with OpenCV), shifted a
// few pixels per frame so no two frames are identical; synthetic textured frames if absent.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace slamperf::bench {

struct FramePair {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgb;    // width*height*3, R G B
  std::vector<uint8_t> depth;  // width*height uint16, little-endian
};

struct BenchFrames {
  std::string source;  // where the pixels came from, for the report
  std::vector<FramePair> frames;
};

// `tum_dir` holds TUM_color.png and TUM_depth.png; an empty or missing one gives synthetic frames.
BenchFrames make_bench_frames(const std::filesystem::path& tum_dir, int count);

}  // namespace slamperf::bench
