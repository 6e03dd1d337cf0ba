#include "surface_cloud.h"

#include <cmath>
#include <cstring>

namespace slamperf::kfusion {

std::vector<float> extract_surface(const std::vector<Voxel>& volume, const VolumeShape& shape,
                                   const Eigen::Matrix4d& T_out_volume) {
  const int X = shape.res[0], Y = shape.res[1], Z = shape.res[2];
  const double h[3] = {shape.voxel_size(0), shape.voxel_size(1), shape.voxel_size(2)};
  const Eigen::Matrix3f R = T_out_volume.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = T_out_volume.topRightCorner<3, 1>().cast<float>();
  std::vector<float> out;
  auto at = [&](int x, int y, int z) -> const Voxel& {
    return volume[static_cast<size_t>(x) + static_cast<size_t>(X) * (static_cast<size_t>(y) + static_cast<size_t>(Y) * static_cast<size_t>(z))];
  };
  for (int z = 0; z < Z; ++z)
    for (int y = 0; y < Y; ++y)
      for (int x = 0; x < X; ++x) {
        const Voxel& a = at(x, y, z);
        if (a.weight == 0) continue;
        const float fa = static_cast<float>(a.tsdf) / kTsdfScale;
        const int nb[3][3] = {{x + 1, y, z}, {x, y + 1, z}, {x, y, z + 1}};
        for (int axis = 0; axis < 3; ++axis) {
          const int* n = nb[axis];
          if (n[0] >= X || n[1] >= Y || n[2] >= Z) continue;
          const Voxel& b = at(n[0], n[1], n[2]);
          if (b.weight == 0) continue;
          const float fb = static_cast<float>(b.tsdf) / kTsdfScale;
          // A crossing from outside (+) to inside (-) or back; truncated pairs are not surface.
          if ((fa > 0) == (fb > 0) || fa - fb == 0 || std::abs(fa) >= 1 || std::abs(fb) >= 1) continue;
          const float s = fa / (fa - fb);
          Eigen::Vector3f p(static_cast<float>((x + 0.5) * h[0]), static_cast<float>((y + 0.5) * h[1]),
                            static_cast<float>((z + 0.5) * h[2]));
          p[axis] += s * static_cast<float>(h[axis]);
          const Eigen::Vector3f q = R * p + t;
          out.insert(out.end(), {q.x(), q.y(), q.z()});
        }
      }
  return out;
}

}  // namespace slamperf::kfusion
