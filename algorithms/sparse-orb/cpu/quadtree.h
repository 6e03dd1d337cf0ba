// ORB-SLAM2's spreading of keypoints over an image area: the area is split into quadrants, and
// the quadrants holding more than one keypoint again, until there are as many non-empty cells
// as keypoints wanted (in the last round the most crowded cells split first, and only while
// the count stays within the target) or no cell can split; each cell then keeps its strongest
// keypoint.
#pragma once

#include <opencv2/core/types.hpp>

#include <vector>

namespace slamperf::sparse_orb {

struct Area {
  float x0, y0, x1, y1;  // [x0, x1) x [y0, y1)
};

// At most `target` of `keys` (all inside `area`), the strongest (response) of each final cell.
std::vector<cv::KeyPoint> distribute_quadtree(const std::vector<cv::KeyPoint>& keys, const Area& area, int target);

}  // namespace slamperf::sparse_orb
