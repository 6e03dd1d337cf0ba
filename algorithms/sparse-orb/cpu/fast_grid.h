// FAST corners over a grid of cells, ORB-SLAM2's way: in every cell of an image area FAST with
// non-maximum suppression at a threshold, and where a cell finds nothing again at a lower one.
// The result is that of cv::FAST run on each cell on its own (a cell's neighbours outside it
// count as no corner), but the corner scores are computed once for the whole area, 16 pixels
// at a time, instead of once per cell and threshold.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace slamperf::sparse_orb {

inline constexpr int kFastCellSize = 30;  // cell side, pixels of the level
inline constexpr int kFastRadius = 3;     // FAST's circle

class FastGrid {
 public:
  // Appends to `out` the corners found in [border, cols - border) x [border, rows - border) of
  // `image` (border >= kFastRadius), cell by cell (rows of cells top to bottom, each left to
  // right), each cell's in row-major order: cv::KeyPoint(x, y, 7, -1, score) as cv::FAST gives.
  // 1 <= min_threshold <= threshold <= 254.
  void detect(const cv::Mat& image, int border, int threshold, int min_threshold, std::vector<cv::KeyPoint>& out);

  // FAST's corner score of every pixel of the area (cv::FAST's: the largest threshold at which
  // the pixel is a corner), 0 where it is below `min_threshold`; outside the area 0.
  const cv::Mat& scores() const { return score_; }
  // The scores where they are above all 8 neighbours', else 0.
  const cv::Mat& peaks() const { return peak_; }

 private:
  void score_area(const cv::Mat& image, int border, int min_threshold);

  cv::Mat score_, peak_;
};

// FastGrid::detect's second half, for a back-end that scores elsewhere (the OpenCL one): the
// cells' corners from the area's scores and peaks (CV_8UC1 images of the level's size).
void collect_cell_corners(const cv::Mat& scores, const cv::Mat& peaks, int border, int threshold, int min_threshold,
                          std::vector<cv::KeyPoint>& out);

}  // namespace slamperf::sparse_orb
