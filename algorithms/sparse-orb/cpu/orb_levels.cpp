#include "orb_levels.h"

#include "fast_grid.h"
#include "quadtree.h"
#include "rotated_brief.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slamperf::sparse_orb {

OrbLevels::OrbLevels(const ExtractorConfig& config, int width, int height)
    : scales_(config.levels, config.scale_factor) {
  const int n = scales_.count();
  for (int l = 0; l < n; ++l) {
    const int w = static_cast<int>(std::lround(width * scales_.inv_scale[static_cast<size_t>(l)]));
    const int h = static_cast<int>(std::lround(height * scales_.inv_scale[static_cast<size_t>(l)]));
    if (w <= 2 * kEdgeThreshold + kFastRadius * 2 || h <= 2 * kEdgeThreshold + kFastRadius * 2)
      throw std::invalid_argument("parameter 'levels': level " + std::to_string(l) + " of a " + std::to_string(width) +
                                  "x" + std::to_string(height) + " image would be " + std::to_string(w) + "x" +
                                  std::to_string(h) + ", too small for ORB patches");
    sizes_.emplace_back(w, h);
  }
  // A geometric share per level, like the levels' areas' square roots (ORB-SLAM2's split).
  const double f = 1.0 / config.scale_factor;
  double share = config.features * (1 - f) / (1 - std::pow(f, n));
  int assigned = 0;
  for (int l = 0; l + 1 < n; ++l) {
    per_level_.push_back(static_cast<int>(std::lround(share)));
    assigned += per_level_.back();
    share *= f;
  }
  per_level_.push_back(std::max(config.features - assigned, 0));
}

void OrbLevels::distribute(int level, const std::vector<cv::KeyPoint>& corners, std::vector<cv::KeyPoint>& out) {
  const cv::Size s = size(level);
  const Area area{static_cast<float>(kEdgeThreshold), static_cast<float>(kEdgeThreshold),
                  static_cast<float>(s.width - kEdgeThreshold), static_cast<float>(s.height - kEdgeThreshold)};
  quadtree_.distribute(corners, area, per_level_[static_cast<size_t>(level)], out);
}

cv::KeyPoint OrbLevels::to_image(const cv::KeyPoint& at_level, int level, float angle) const {
  const float scale = static_cast<float>(scales_.scale[static_cast<size_t>(level)]);
  cv::KeyPoint k = at_level;
  k.angle = angle;
  k.octave = level;
  k.size = static_cast<float>(kPatchSize) * scale;
  // Pixel centres: level pixel x covers finest-level pixels [x s, (x + 1) s), centre (x + 1/2) s - 1/2.
  k.pt = (k.pt + cv::Point2f(0.5f, 0.5f)) * scale - cv::Point2f(0.5f, 0.5f);
  return k;
}

}  // namespace slamperf::sparse_orb
