#include "quadtree.h"

#include <algorithm>
#include <cmath>

namespace slamperf::sparse_orb {

bool Quadtree::can_split(const Node& n) const {
  // A cell narrower than a pixel only holds keypoints at (nearly) one position.
  return n.size() > 1 && n.area.x1 - n.area.x0 >= 1 && n.area.y1 - n.area.y0 >= 1;
}

void Quadtree::split(const Node& n, const std::vector<cv::KeyPoint>& keys, std::vector<Node>& children) {
  const float xm = (n.area.x0 + n.area.x1) / 2, ym = (n.area.y0 + n.area.y1) / 2;
  const Area q[4] = {{n.area.x0, n.area.y0, xm, ym},
                     {xm, n.area.y0, n.area.x1, ym},
                     {n.area.x0, ym, xm, n.area.y1},
                     {xm, ym, n.area.x1, n.area.y1}};
  // Members keep their order within each quadrant (the strongest's tie-break).
  for (int c = 0; c < 4; ++c) {
    const int begin = static_cast<int>(next_index_.size());
    for (int m = n.begin; m < n.end; ++m) {
      const int i = index_[static_cast<size_t>(m)];
      const cv::Point2f& p = keys[static_cast<size_t>(i)].pt;
      if ((p.x < xm ? 0 : 1) + (p.y < ym ? 0 : 2) == c) next_index_.push_back(i);
    }
    const int end = static_cast<int>(next_index_.size());
    if (end > begin) children.push_back({q[c], begin, end, 0});
  }
}

void Quadtree::distribute(const std::vector<cv::KeyPoint>& keys, const Area& area, int target,
                          std::vector<cv::KeyPoint>& out) {
  if (keys.empty() || target <= 0) return;
  // Square-ish first cells: as many side by side as the area is wider than high.
  const float w = area.x1 - area.x0, h = area.y1 - area.y0;
  const int first = std::max(1, static_cast<int>(std::lround(w / h)));
  const float cell_w = w / static_cast<float>(first);
  const auto first_cell = [&](size_t k) {
    return std::clamp(static_cast<int>((keys[k].pt.x - area.x0) / cell_w), 0, first - 1);
  };
  index_.clear();
  nodes_.clear();
  for (int c = 0; c < first; ++c) {
    const int begin = static_cast<int>(index_.size());
    for (size_t k = 0; k < keys.size(); ++k)
      if (first_cell(k) == c) index_.push_back(static_cast<int>(k));
    const int end = static_cast<int>(index_.size());
    if (end > begin)
      nodes_.push_back({{area.x0 + cell_w * static_cast<float>(c), area.y0,
                         area.x0 + cell_w * static_cast<float>(c + 1), area.y1},
                        begin, end, 0});
  }

  const size_t wanted = static_cast<size_t>(target);
  // Carries node `n` into the next round unsplit.
  const auto keep = [&](const Node& n) {
    const int begin = static_cast<int>(next_index_.size());
    next_index_.insert(next_index_.end(), index_.begin() + n.begin, index_.begin() + n.end);
    next_.push_back({n.area, begin, static_cast<int>(next_index_.size()), 0});
  };
  while (nodes_.size() < wanted) {
    const size_t splittable =
        static_cast<size_t>(std::count_if(nodes_.begin(), nodes_.end(), [&](const Node& n) { return can_split(n); }));
    if (splittable == 0) break;
    next_.clear();
    next_index_.clear();
    if (nodes_.size() + 3 * splittable < wanted) {
      for (const Node& n : nodes_)
        if (can_split(n)) split(n, keys, next_);
        else keep(n);
    } else {
      // Last round: the most crowded cells first (ties in their order), as long as a split does
      // not overshoot.
      for (size_t i = 0; i < nodes_.size(); ++i) nodes_[i].order = static_cast<int>(i);
      std::sort(nodes_.begin(), nodes_.end(), [](const Node& a, const Node& b) {
        return a.size() != b.size() ? a.size() > b.size() : a.order < b.order;
      });
      size_t count = nodes_.size();
      for (const Node& n : nodes_) {
        children_.clear();
        const size_t mark = next_index_.size();
        if (count < wanted && can_split(n)) split(n, keys, children_);
        if (children_.empty() || count + children_.size() - 1 > wanted) {
          next_index_.resize(mark);
          keep(n);
          continue;
        }
        count += children_.size() - 1;
        next_.insert(next_.end(), children_.begin(), children_.end());
      }
      if (count == nodes_.size()) break;  // no split fits any more
    }
    nodes_.swap(next_);
    index_.swap(next_index_);
  }

  for (const Node& n : nodes_) {
    int best = index_[static_cast<size_t>(n.begin)];
    for (int m = n.begin; m < n.end; ++m) {
      const int i = index_[static_cast<size_t>(m)];
      if (keys[static_cast<size_t>(i)].response > keys[static_cast<size_t>(best)].response) best = i;
    }
    out.push_back(keys[static_cast<size_t>(best)]);
  }
}

std::vector<cv::KeyPoint> distribute_quadtree(const std::vector<cv::KeyPoint>& keys, const Area& area, int target) {
  std::vector<cv::KeyPoint> out;
  Quadtree().distribute(keys, area, target, out);
  return out;
}

}  // namespace slamperf::sparse_orb
