// Reads the vertex positions of a PLY file (ascii or binary_little_endian), e.g. the ICL-NUIM
// living-room model, for the ground-truth point cloud. Faces and other elements are skipped.
#pragma once

#include <filesystem>
#include <vector>

namespace slamperf::cloud {

// x y z of every vertex, in file order. Throws UserError naming the file and the line (header,
// ascii body) or byte offset (binary body) on anything malformed or truncated;
// binary_big_endian is refused.
std::vector<float> read_ply_vertices(const std::filesystem::path& file);

}  // namespace slamperf::cloud
