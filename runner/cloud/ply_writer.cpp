#include "runner/cloud/ply_writer.h"

#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "runner/common/error.h"

namespace slamperf::cloud {

void write_ply_vertices(const std::filesystem::path& file, std::span<const float> xyz) {
  static_assert(std::endian::native == std::endian::little, "PLY writer assumes a little-endian host");
  if (xyz.size() % 3 != 0) throw UserError(file.string() + ": point data is not x y z triplets");
  const std::filesystem::path partial = file.string() + ".partial";
  std::FILE* f = std::fopen(partial.c_str(), "wb");
  if (!f) throw UserError(file.string() + ": cannot create: " + std::strerror(errno));
  const std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by slamperf\nelement vertex " +
                             std::to_string(xyz.size() / 3) +
                             "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  bool ok = std::fwrite(header.data(), 1, header.size(), f) == header.size();
  if (ok && !xyz.empty()) ok = std::fwrite(xyz.data(), sizeof(float), xyz.size(), f) == xyz.size();
  const int saved_errno = errno;
  if (std::fclose(f) != 0) ok = false;
  if (!ok) {
    std::remove(partial.c_str());
    throw UserError(file.string() + ": write failed: " + std::strerror(saved_errno));
  }
  if (std::rename(partial.c_str(), file.c_str()) != 0) {
    const int e = errno;
    std::remove(partial.c_str());
    throw UserError(file.string() + ": cannot rename from " + partial.string() + ": " + std::strerror(e));
  }
}

}  // namespace slamperf::cloud
