// A plugin's map as a file: xyz points as a binary little-endian PLY (what `slamperf eval
// --cloud`, CloudCompare and MeshLab read).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace slamperf::ply {

// `xyz` holds x, y, z triplets. Throws std::runtime_error naming the file when it cannot be written.
void write_points(const std::filesystem::path& file, const std::vector<float>& xyz, const std::string& comment);

}  // namespace slamperf::ply
