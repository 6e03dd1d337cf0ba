#include "frame.h"

#include <algorithm>
#include <cmath>

namespace slamperf::sparse_orb {
namespace {

// Neighbours deeper or nearer than 1/kDepthEdgeRatio of the depth mark a depth edge.
constexpr int kDepthEdgeRatio = 20;

}  // namespace

void Frame::index(const Camera& camera) {
  grid_cols_ = (camera.width + kCell - 1) / kCell;
  grid_rows_ = (camera.height + kCell - 1) / kCell;
  const size_t cells = static_cast<size_t>(grid_cols_ * grid_rows_);
  cell_start_.assign(cells + 1, 0);
  feature_cell_.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const int cx = static_cast<int>(std::floor(points[i].x / kCell));
    const int cy = static_cast<int>(std::floor(points[i].y / kCell));
    const bool inside = cx >= 0 && cy >= 0 && cx < grid_cols_ && cy < grid_rows_;  // undistorted into the image
    feature_cell_[i] = inside ? cy * grid_cols_ + cx : -1;
    if (inside) ++cell_start_[static_cast<size_t>(feature_cell_[i]) + 1];
  }
  for (size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(static_cast<size_t>(cell_start_[cells]));
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t i = 0; i < points.size(); ++i)
    if (feature_cell_[i] >= 0)
      cell_items_[static_cast<size_t>(cursor_[static_cast<size_t>(feature_cell_[i])]++)] = static_cast<int>(i);
  map_point.assign(points.size(), -1);
  outlier.assign(points.size(), 0);
}

void Frame::features_in_area(double u, double v, double radius, int min_level, int max_level,
                             std::vector<int>& out) const {
  out.clear();
  const int x0 = std::max(0, static_cast<int>(std::floor((u - radius) / kCell)));
  const int x1 = std::min(grid_cols_ - 1, static_cast<int>(std::floor((u + radius) / kCell)));
  const int y0 = std::max(0, static_cast<int>(std::floor((v - radius) / kCell)));
  const int y1 = std::min(grid_rows_ - 1, static_cast<int>(std::floor((v + radius) / kCell)));
  const double r2 = radius * radius;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const auto c = static_cast<size_t>(y * grid_cols_ + x);
      for (int j = cell_start_[c]; j < cell_start_[c + 1]; ++j) {
        const int i = cell_items_[static_cast<size_t>(j)];
        const cv::KeyPoint& k = features.keys[static_cast<size_t>(i)];
        if (k.octave < min_level || k.octave > max_level) continue;
        const double du = points[static_cast<size_t>(i)].x - u, dv = points[static_cast<size_t>(i)].y - v;
        if (du * du + dv * dv <= r2) out.push_back(i);
      }
    }
}

void attach_depth(Frame& frame, const Camera& camera, const cv::Mat& depth, double metres_per_unit) {
  const size_t n = frame.points.size();
  frame.depth.assign(n, -1.f);
  frame.u_right.assign(n, -1.f);
  for (size_t i = 0; i < n; ++i) {
    const cv::Point2f& p = frame.features.keys[i].pt;
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    if (x < 1 || y < 1 || x + 1 >= depth.cols || y + 1 >= depth.rows) continue;
    const uint16_t raw = depth.at<uint16_t>(y, x);
    if (raw == 0) continue;
    // A corner on a depth edge (an object's outline against what is behind it) has no single
    // depth: it moves along the outline as the camera moves. Such features stay 2-D.
    bool edge = false;
    for (int dy = -1; dy <= 1 && !edge; ++dy)
      for (int dx = -1; dx <= 1 && !edge; ++dx) {
        const int r = depth.at<uint16_t>(y + dy, x + dx);
        edge = r == 0 || std::abs(r - static_cast<int>(raw)) * kDepthEdgeRatio > raw;
      }
    if (edge) continue;
    const double d = raw * metres_per_unit;
    frame.depth[i] = static_cast<float>(d);
    frame.u_right[i] = static_cast<float>(frame.points[i].x - camera.bf / d);
  }
}

}  // namespace slamperf::sparse_orb
