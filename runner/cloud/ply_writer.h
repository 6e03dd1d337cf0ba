// Writes xyz points as a binary little-endian PLY (one `vertex` element, float x y z), the
// format read_ply_vertices, MeshLab, CloudCompare and Open3D all read.
#pragma once

#include <filesystem>
#include <span>

namespace slamperf::cloud {

// `xyz` holds x y z triplets. Writes "<file>.partial" and renames it, so a reader never sees
// a half-written cloud. Throws UserError naming the file when it cannot be written.
void write_ply_vertices(const std::filesystem::path& file, std::span<const float> xyz);

}  // namespace slamperf::cloud
