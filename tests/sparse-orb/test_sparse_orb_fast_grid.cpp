// The CPU extractor's vectorised stages against the plain code they replace: FastGrid against
// cv::FAST run on every cell on its own (ORB-SLAM2's loop), and the rotated BRIEF descriptor
// against its test pairs sampled one by one, and the 7x7 blur before the descriptor against
// cv::GaussianBlur. All must agree exactly.
#include "fast_grid.h"
#include "gaussian_blur.h"
#include "rotated_brief.h"
#include "tests/sparse-orb/textured_image.h"

#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace slamperf::sparse_orb {
namespace {

// ORB-SLAM2's cell loop: cv::FAST with non-maximum suppression on each cell widened by FAST's
// radius, and at the lower threshold where a cell finds nothing.
std::vector<cv::KeyPoint> fast_per_cell(const cv::Mat& img, int border, int threshold, int min_threshold) {
  const int lo = border - kFastRadius;
  const int hi_x = img.cols - border + kFastRadius, hi_y = img.rows - border + kFastRadius;
  const int span_x = hi_x - lo - 2 * kFastRadius, span_y = hi_y - lo - 2 * kFastRadius;
  const int cols = std::max(1, span_x / kFastCellSize), rows = std::max(1, span_y / kFastCellSize);
  const int cell_w = (span_x + cols - 1) / cols, cell_h = (span_y + rows - 1) / rows;
  std::vector<cv::KeyPoint> all, cell_keys;
  for (int r = 0; r < rows; ++r) {
    const int y0 = lo + r * cell_h;
    if (y0 + 2 * kFastRadius >= hi_y) break;
    const int y1 = std::min(y0 + cell_h + 2 * kFastRadius, hi_y);
    for (int c = 0; c < cols; ++c) {
      const int x0 = lo + c * cell_w;
      if (x0 + 2 * kFastRadius >= hi_x) break;
      const int x1 = std::min(x0 + cell_w + 2 * kFastRadius, hi_x);
      const cv::Mat cell = img(cv::Range(y0, y1), cv::Range(x0, x1));
      cv::FAST(cell, cell_keys, threshold, true);
      if (cell_keys.empty()) cv::FAST(cell, cell_keys, min_threshold, true);
      for (cv::KeyPoint& k : cell_keys) {
        k.pt += cv::Point2f(static_cast<float>(x0), static_cast<float>(y0));
        all.push_back(k);
      }
    }
  }
  return all;
}

void expect_same_keypoints(const std::vector<cv::KeyPoint>& expected, const std::vector<cv::KeyPoint>& got) {
  ASSERT_EQ(expected.size(), got.size());
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(expected[i].pt, got[i].pt) << "keypoint " << i;
    ASSERT_EQ(expected[i].response, got[i].response) << "keypoint " << i;
    ASSERT_EQ(expected[i].size, got[i].size);
    ASSERT_EQ(expected[i].angle, got[i].angle);
    ASSERT_EQ(expected[i].octave, got[i].octave);
  }
}

struct FastCase {
  int width, height;
  uint64_t seed;
  double contrast;
  int threshold, min_threshold;
};

class FastGridAgainstCvFast : public ::testing::TestWithParam<FastCase> {};

TEST_P(FastGridAgainstCvFast, SameCornersInTheSameOrderOnEveryLevel) {
  const FastCase& p = GetParam();
  cv::Mat level = test::textured_image(p.width, p.height, p.seed, p.contrast);
  FastGrid grid;
  int fallback_levels = 0;
  for (int l = 0; l < 4 && level.cols > 2 * 19 + 8 && level.rows > 2 * 19 + 8; ++l) {
    std::vector<cv::KeyPoint> got;
    grid.detect(level, 19, p.threshold, p.min_threshold, got);
    const std::vector<cv::KeyPoint> expected = fast_per_cell(level, 19, p.threshold, p.min_threshold);
    SCOPED_TRACE("level " + std::to_string(l));
    expect_same_keypoints(expected, got);
    std::vector<cv::KeyPoint> strict;
    cv::FAST(level, strict, p.threshold, true);
    fallback_levels += got.size() > strict.size() ? 1 : 0;
    cv::resize(level, level, cv::Size(static_cast<int>(std::lround(level.cols / 1.2)),
                                      static_cast<int>(std::lround(level.rows / 1.2))));
  }
  if (p.min_threshold < p.threshold && p.contrast < 0.5) {
    EXPECT_GT(fallback_levels, 0) << "no cell fell back";
  }
}

INSTANTIATE_TEST_SUITE_P(Images, FastGridAgainstCvFast,
                         ::testing::Values(FastCase{640, 480, 11, 1.0, 20, 7}, FastCase{640, 480, 12, 0.15, 20, 7},
                                           FastCase{333, 217, 13, 1.0, 12, 12}, FastCase{101, 77, 14, 0.5, 40, 5},
                                           FastCase{752, 480, 15, 0.3, 20, 1}),
                         [](const ::testing::TestParamInfo<FastCase>& i) {
                           const FastCase& c = i.param;
                           return std::to_string(c.width) + "x" + std::to_string(c.height) + "_contrast" +
                                  std::to_string(static_cast<int>(c.contrast * 100)) + "_fast" +
                                  std::to_string(c.threshold) + "_" + std::to_string(c.min_threshold);
                         });

// The descriptor as first written: each test point rotated and sampled on its own.
Descriptor brief_point_by_point(const cv::Mat& image, int x, int y, float angle_deg,
                                const std::vector<cv::Point>& points) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
  const auto nearest = [](float v) { return static_cast<int>(v + (v >= 0 ? 0.5f : -0.5f)); };
  const auto at = [&](cv::Point q) {
    const float fx = static_cast<float>(q.x), fy = static_cast<float>(q.y);
    return image.at<uint8_t>(y + nearest(s * fx + c * fy), x + nearest(c * fx - s * fy));
  };
  Descriptor d{};
  for (size_t i = 0; i < 256; ++i)
    if (at(points[2 * i]) < at(points[2 * i + 1])) d[i / 8] = static_cast<uint8_t>(d[i / 8] | (1u << (i % 8)));
  return d;
}

TEST(Gaussian7, EqualsOpenCvsBlurBitForBit) {
  cv::Mat noise(97, 131, CV_8UC1);
  cv::randu(noise, 0, 256);
  // Textured, low-contrast and odd-sized images, random noise, images narrower than the
  // kernel, and bright ones (the column pass's saturated sums).
  const cv::Mat images[] = {test::textured_image(640, 480, 3), test::textured_image(333, 217, 4, 0.15),
                            test::textured_image(53, 200, 5), noise, noise(cv::Rect(0, 0, 6, 5)).clone(),
                            noise(cv::Rect(0, 0, 2, 3)).clone(), noise(cv::Rect(0, 0, 1, 1)).clone(),
                            cv::Mat(30, 40, CV_8UC1, cv::Scalar(255)), cv::Mat(30, 40, CV_8UC1, cv::Scalar(254))};
  Gaussian7 blur;
  cv::Mat ours, theirs;
  for (const cv::Mat& img : images) {  // one Gaussian7 for all: its buffer resizes between them
    blur.apply(img, ours);
    cv::GaussianBlur(img, theirs, cv::Size(7, 7), 2, 2, cv::BORDER_REFLECT_101);
    ASSERT_EQ(ours.size(), img.size());
    EXPECT_EQ(cv::countNonZero(ours != theirs), 0) << img.cols << "x" << img.rows;
  }
  EXPECT_THROW(blur.apply(images[0], const_cast<cv::Mat&>(images[0])), std::invalid_argument);
}

TEST(RotatedBrief, EqualsTheTestsSampledOneByOne) {
  const cv::Mat img = test::textured_image(200, 200, 21);
  const std::vector<cv::Point> points = brief_pattern();
  ASSERT_EQ(points.size(), 512u);
  for (const cv::Point& q : points) ASSERT_LE(q.x * q.x + q.y * q.y, kPatchRadius * kPatchRadius);
  cv::RNG rng(5);
  for (int i = 0; i < 400; ++i) {
    const int x = rng.uniform(kPatchRadius + 1, 200 - kPatchRadius - 1);
    const int y = rng.uniform(kPatchRadius + 1, 200 - kPatchRadius - 1);
    // Every 45 degrees exactly (sines and cosines of 0 and +-1: ties in the rounding) and random angles.
    const float angle = i < 64 ? static_cast<float>(45 * (i % 8)) : rng.uniform(0.f, 360.f);
    Descriptor got;
    rotated_brief(img, x, y, angle, got);
    ASSERT_EQ(brief_point_by_point(img, x, y, angle, points), got) << "at " << x << "," << y << " angle " << angle;
  }
}

}  // namespace
}  // namespace slamperf::sparse_orb
