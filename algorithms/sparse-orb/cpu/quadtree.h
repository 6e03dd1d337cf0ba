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

// The spreading with its working memory kept from call to call (no allocation once it has
// grown to the largest input).
class Quadtree {
 public:
  // Appends to `out` at most `target` of `keys` (all inside `area`), the strongest (response)
  // of each final cell.
  void distribute(const std::vector<cv::KeyPoint>& keys, const Area& area, int target, std::vector<cv::KeyPoint>& out);

 private:
  struct Node {
    Area area;
    int begin, end;  // members: indices into the keys, index_[begin, end)
    int order;       // position before the last round's sort (ties keep it)
    int size() const { return end - begin; }
  };
  bool can_split(const Node& n) const;
  // Appends the non-empty quadrants of `n` to `children`, their members to next_index_.
  void split(const Node& n, const std::vector<cv::KeyPoint>& keys, std::vector<Node>& children);

  std::vector<int> index_, next_index_;
  std::vector<Node> nodes_, next_, children_;
};

// The same, returning a new vector.
std::vector<cv::KeyPoint> distribute_quadtree(const std::vector<cv::KeyPoint>& keys, const Area& area, int target);

}  // namespace slamperf::sparse_orb
