#include "algorithms/common/ply/point_cloud_ply.h"

#include <bit>
#include <fstream>
#include <stdexcept>

namespace slamperf::ply {

void write_points(const std::filesystem::path& file, const std::vector<float>& xyz, const std::string& comment) {
  static_assert(std::endian::native == std::endian::little, "the PLY is written as little-endian");
  std::ofstream f(file, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write " + file.string());
  f << "ply\nformat binary_little_endian 1.0\ncomment " << comment << "\nelement vertex " << xyz.size() / 3
    << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  f.write(reinterpret_cast<const char*>(xyz.data()), static_cast<std::streamsize>(xyz.size() / 3 * 3 * sizeof(float)));
  if (!f) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace slamperf::ply
