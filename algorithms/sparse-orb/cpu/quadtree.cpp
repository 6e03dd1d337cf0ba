#include "quadtree.h"

#include <algorithm>
#include <cmath>

namespace slamperf::sparse_orb {
namespace {

struct Node {
  Area area;
  std::vector<int> members;  // indices into the keypoints
};

bool can_split(const Node& n) {
  // A cell narrower than a pixel only holds keypoints at (nearly) one position.
  return n.members.size() > 1 && n.area.x1 - n.area.x0 >= 1 && n.area.y1 - n.area.y0 >= 1;
}

// Appends the non-empty quadrants of `n` to `out`.
void split(const Node& n, const std::vector<cv::KeyPoint>& keys, std::vector<Node>& out) {
  const float xm = (n.area.x0 + n.area.x1) / 2, ym = (n.area.y0 + n.area.y1) / 2;
  Node q[4] = {{{n.area.x0, n.area.y0, xm, ym}, {}},
               {{xm, n.area.y0, n.area.x1, ym}, {}},
               {{n.area.x0, ym, xm, n.area.y1}, {}},
               {{xm, ym, n.area.x1, n.area.y1}, {}}};
  for (int i : n.members) {
    const cv::Point2f& p = keys[static_cast<size_t>(i)].pt;
    q[(p.x < xm ? 0 : 1) + (p.y < ym ? 0 : 2)].members.push_back(i);
  }
  for (Node& c : q)
    if (!c.members.empty()) out.push_back(std::move(c));
}

}  // namespace

std::vector<cv::KeyPoint> distribute_quadtree(const std::vector<cv::KeyPoint>& keys, const Area& area, int target) {
  std::vector<cv::KeyPoint> result;
  if (keys.empty() || target <= 0) return result;
  // Square-ish first cells: as many side by side as the area is wider than high.
  const float w = area.x1 - area.x0, h = area.y1 - area.y0;
  const int first = std::max(1, static_cast<int>(std::lround(w / h)));
  const float cell_w = w / static_cast<float>(first);
  std::vector<Node> nodes(static_cast<size_t>(first));
  for (int i = 0; i < first; ++i)
    nodes[static_cast<size_t>(i)].area = {area.x0 + cell_w * static_cast<float>(i), area.y0,
                                          area.x0 + cell_w * static_cast<float>(i + 1), area.y1};
  for (size_t k = 0; k < keys.size(); ++k) {
    const int c = std::clamp(static_cast<int>((keys[k].pt.x - area.x0) / cell_w), 0, first - 1);
    nodes[static_cast<size_t>(c)].members.push_back(static_cast<int>(k));
  }
  std::erase_if(nodes, [](const Node& n) { return n.members.empty(); });

  const size_t wanted = static_cast<size_t>(target);
  std::vector<Node> next;
  while (nodes.size() < wanted) {
    const size_t splittable = static_cast<size_t>(std::count_if(nodes.begin(), nodes.end(), can_split));
    if (splittable == 0) break;
    next.clear();
    if (nodes.size() + 3 * splittable < wanted) {
      for (const Node& n : nodes)
        if (can_split(n)) split(n, keys, next);
        else next.push_back(n);
    } else {
      // Last round: the most crowded cells first, as long as a split does not overshoot.
      std::stable_sort(nodes.begin(), nodes.end(),
                       [](const Node& a, const Node& b) { return a.members.size() > b.members.size(); });
      size_t count = nodes.size();
      std::vector<Node> children;
      for (const Node& n : nodes) {
        children.clear();
        if (count < wanted && can_split(n)) split(n, keys, children);
        if (children.empty() || count + children.size() - 1 > wanted) {
          next.push_back(n);
          continue;
        }
        count += children.size() - 1;
        for (Node& c : children) next.push_back(std::move(c));
      }
      if (count == nodes.size()) break;  // no split fits any more
    }
    nodes.swap(next);
  }

  result.reserve(nodes.size());
  for (const Node& n : nodes) {
    int best = n.members.front();
    for (int i : n.members)
      if (keys[static_cast<size_t>(i)].response > keys[static_cast<size_t>(best)].response) best = i;
    result.push_back(keys[static_cast<size_t>(best)]);
  }
  return result;
}

}  // namespace slamperf::sparse_orb
