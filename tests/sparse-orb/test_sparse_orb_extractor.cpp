// The CPU ORB extractor (ORB-SLAM2's recipe): how many features, how they spread over the image
// and the pyramid, the FAST fallback, rotation invariance of orientation + descriptor, and the
// quadtree's spreading on its own.
#include "orb_extractor.h"
#include "quadtree.h"
#include "tests/sparse-orb/textured_image.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cmath>
#include <numeric>

namespace slamperf::sparse_orb {
namespace {

ExtractorConfig default_config(int features = 1000) {
  ExtractorConfig c;
  c.features = features;
  return c;
}

Features extract(const cv::Mat& img, const ExtractorConfig& c) {
  OrbExtractor orb(c, img.cols, img.rows);
  Features f;
  orb.extract(img, f);
  return f;
}

TEST(OrbExtractor, DeliversCloseToTheRequestedCountWithADescriptorEach) {
  const cv::Mat img = test::textured_image(640, 480, 1);
  const Features f = extract(img, default_config());
  EXPECT_LE(f.keys.size(), 1000u);
  EXPECT_GE(f.keys.size(), 950u);
  EXPECT_EQ(f.descriptors.size(), f.keys.size());
}

TEST(OrbExtractor, SpreadsFeaturesOverTheWholeImageEvenWhereCornersAreWeak) {
  // The right half at a third of the contrast: its corners score lower everywhere, so a plain
  // strongest-first choice (cv::ORB's) would leave it nearly empty.
  cv::Mat img = test::textured_image(640, 480, 2);
  cv::Mat right = img.colRange(320, 640);
  right.convertTo(right, CV_8UC1, 0.35, 128 * 0.65);
  const Features f = extract(img, default_config());
  int cells[4][4] = {};
  for (const cv::KeyPoint& k : f.keys) ++cells[static_cast<int>(k.pt.y / 120)][static_cast<int>(k.pt.x / 160)];
  // An even spread gives about 62 a cell. The bound leaves room for the platforms' OpenCV
  // kernels (pyramid, blur), which round differently: aarch64's NEON build puts 26 in one cell.
  for (auto& row : cells)
    for (int n : row) EXPECT_GE(n, 20);
}

TEST(OrbExtractor, KeypointsCarryTheirLevelsScaleAndStayInsideTheLevelsBorder) {
  const cv::Mat img = test::textured_image(640, 480, 3);
  const ExtractorConfig c = default_config();
  OrbExtractor orb(c, img.cols, img.rows);
  Features f;
  orb.extract(img, f);
  std::vector<int> per_level(static_cast<size_t>(c.levels), 0);
  for (const cv::KeyPoint& k : f.keys) {
    ASSERT_GE(k.octave, 0);
    ASSERT_LT(k.octave, c.levels);
    ++per_level[static_cast<size_t>(k.octave)];
    const double s = std::pow(c.scale_factor, k.octave);
    EXPECT_NEAR(k.size, 31 * s, 1e-3);
    // The level's pixel the keypoint came from is kEdgeThreshold inside that level's image.
    const cv::Mat& level = orb.level_image(k.octave);
    const double x = (k.pt.x + 0.5) / s - 0.5, y = (k.pt.y + 0.5) / s - 0.5;
    EXPECT_GE(x, kEdgeThreshold - 1e-3);
    EXPECT_GE(y, kEdgeThreshold - 1e-3);
    EXPECT_LT(x, level.cols - kEdgeThreshold + 1e-3);
    EXPECT_LT(y, level.rows - kEdgeThreshold + 1e-3);
    EXPECT_GE(k.angle, 0.f);
    EXPECT_LT(k.angle, 360.f);
  }
  const std::vector<int>& wanted = orb.features_per_level();
  EXPECT_EQ(std::accumulate(wanted.begin(), wanted.end(), 0), c.features);
  for (int l = 0; l < c.levels; ++l) {
    const size_t i = static_cast<size_t>(l);
    if (l > 0) {
      EXPECT_LT(wanted[i], wanted[i - 1]);
    }
    EXPECT_LE(per_level[i], wanted[i]) << "level " << l;
    EXPECT_GE(per_level[i], wanted[i] * 8 / 10) << "level " << l;
    // Each level's image is the previous one scaled down by the factor.
    const cv::Mat& level = orb.level_image(l);
    EXPECT_NEAR(level.cols, 640 / std::pow(c.scale_factor, l), 0.51);
    EXPECT_NEAR(level.rows, 480 / std::pow(c.scale_factor, l), 0.51);
  }
}

TEST(OrbExtractor, LowContrastCellsFallBackToTheMinimumThreshold) {
  // Texture contrast so low that FAST 20 finds few corners; the fallback threshold 7 finds them.
  const cv::Mat img = test::textured_image(640, 480, 4, 0.12);
  ExtractorConfig with_fallback = default_config();
  ExtractorConfig without = default_config();
  without.fast_min_threshold = without.fast_threshold;
  const size_t n_with = extract(img, with_fallback).keys.size();
  const size_t n_without = extract(img, without).keys.size();
  EXPECT_GE(n_with, 800u);
  EXPECT_LT(n_without * 2, n_with) << n_without << " without fallback, " << n_with << " with";
}

TEST(OrbExtractor, SameImageSameFeatures) {
  const cv::Mat img = test::textured_image(320, 240, 5);
  const Features a = extract(img, default_config(500)), b = extract(img, default_config(500));
  ASSERT_EQ(a.keys.size(), b.keys.size());
  for (size_t i = 0; i < a.keys.size(); ++i) {
    EXPECT_EQ(a.keys[i].pt, b.keys[i].pt);
    EXPECT_EQ(a.keys[i].angle, b.keys[i].angle);
    EXPECT_EQ(a.descriptors[i], b.descriptors[i]);
  }
}

TEST(OrbExtractor, OrientationAndDescriptorFollowAQuarterTurn) {
  const cv::Mat img = test::textured_image(480, 480, 6);
  cv::Mat turned;
  cv::rotate(img, turned, cv::ROTATE_90_CLOCKWISE);  // (x, y) -> (H - 1 - y, x)
  const ExtractorConfig c = default_config(500);
  const Features a = extract(img, c), b = extract(turned, c);
  int same_place = 0, matched = 0, angle_ok = 0;
  for (size_t i = 0; i < a.keys.size(); ++i) {
    if (a.keys[i].octave != 0) continue;
    const cv::Point2f expected(479 - a.keys[i].pt.y, a.keys[i].pt.x);
    for (size_t j = 0; j < b.keys.size(); ++j) {
      if (b.keys[j].octave != 0 || cv::norm(b.keys[j].pt - expected) > 0.5) continue;
      ++same_place;
      if (hamming(a.descriptors[i], b.descriptors[j]) <= 40) ++matched;
      const double d = std::fmod(b.keys[j].angle - a.keys[i].angle + 720.0, 360.0);
      if (std::abs(d - 90) < 2) ++angle_ok;
    }
  }
  ASSERT_GE(same_place, 50);
  EXPECT_GE(angle_ok, same_place * 9 / 10) << same_place << " corners found at the same place";
  EXPECT_GE(matched, same_place * 8 / 10) << same_place << " corners found at the same place";
}

TEST(Quadtree, KeepsIsolatedKeypointsNextToACrowdAndAtMostTheTarget) {
  std::vector<cv::KeyPoint> keys;
  // 400 strong keypoints crowded in one corner, 8 weak ones scattered over the rest.
  for (int i = 0; i < 400; ++i) keys.emplace_back(cv::Point2f(static_cast<float>(i % 20), static_cast<float>(i / 20)), 7.f, -1.f, 100.f + static_cast<float>(i));
  const cv::Point2f lonely[8] = {{300, 20}, {600, 40}, {100, 400}, {620, 460}, {320, 240}, {500, 300}, {200, 150}, {40, 300}};
  for (const cv::Point2f& p : lonely) keys.emplace_back(p, 7.f, -1.f, 1.f);
  const std::vector<cv::KeyPoint> kept = distribute_quadtree(keys, {0, 0, 640, 480}, 40);
  EXPECT_LE(kept.size(), 40u);
  EXPECT_GE(kept.size(), 35u);
  int lonely_kept = 0;
  for (const cv::KeyPoint& k : kept) lonely_kept += k.response == 1.f ? 1 : 0;
  EXPECT_EQ(lonely_kept, 8);
}

}  // namespace
}  // namespace slamperf::sparse_orb
