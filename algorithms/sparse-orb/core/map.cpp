#include "map.h"

#include <algorithm>
#include <cmath>

namespace slamperf::sparse_orb {

int MapPoint::predict_level(double distance, const ScaleLevels& levels) const {
  const int level = static_cast<int>(std::ceil(std::log(max_distance / distance) / levels.log_factor));
  return std::clamp(level, 0, levels.count() - 1);
}

void Map::local_points(int window, int stamp, std::vector<int>& out) {
  out.clear();
  const size_t first = keyframes.size() > static_cast<size_t>(window) ? keyframes.size() - static_cast<size_t>(window) : 0;
  for (size_t k = keyframes.size(); k-- > first;)
    for (int id : keyframes[k].points) {
      MapPoint& p = points[static_cast<size_t>(id)];
      if (p.bad || p.last_local_stamp == stamp) continue;
      p.last_local_stamp = stamp;
      out.push_back(id);
    }
}

std::vector<float> Map::cloud() const {
  std::vector<float> xyz;
  for (const MapPoint& p : points)
    if (!p.bad)
      for (int a = 0; a < 3; ++a) xyz.push_back(static_cast<float>(p.position[a]));
  return xyz;
}

}  // namespace slamperf::sparse_orb
