#include "orb_extractor.h"

#include "fast_grid.h"
#include "quadtree.h"
#include "rotated_brief.h"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slamperf::sparse_orb {

OrbExtractor::OrbExtractor(const ExtractorConfig& config, int width, int height)
    : config_(config), levels_(config.levels, config.scale_factor) {
  const int n = levels_.count();
  pyramid_.resize(static_cast<size_t>(n));
  smoothed_.resize(static_cast<size_t>(n));
  level_keys_.resize(static_cast<size_t>(n));
  for (int l = 0; l < n; ++l) {
    const int w = static_cast<int>(std::lround(width * levels_.inv_scale[static_cast<size_t>(l)]));
    const int h = static_cast<int>(std::lround(height * levels_.inv_scale[static_cast<size_t>(l)]));
    if (w <= 2 * kEdgeThreshold + kFastRadius * 2 || h <= 2 * kEdgeThreshold + kFastRadius * 2)
      throw std::invalid_argument("parameter 'levels': level " + std::to_string(l) + " of a " + std::to_string(width) +
                                  "x" + std::to_string(height) + " image would be " + std::to_string(w) + "x" +
                                  std::to_string(h) + ", too small for ORB patches");
    pyramid_[static_cast<size_t>(l)].create(h, w, CV_8UC1);
    smoothed_[static_cast<size_t>(l)].create(h, w, CV_8UC1);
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

std::string OrbExtractor::describe() const {
  return "ORB on the CPU: " + std::to_string(config_.features) + " features, " + std::to_string(levels_.count()) +
         " levels x " + std::to_string(config_.scale_factor).substr(0, 4) + ", FAST " +
         std::to_string(config_.fast_threshold) + "/" + std::to_string(config_.fast_min_threshold);
}

void OrbExtractor::detect(int level) {
  const cv::Mat& img = pyramid_[static_cast<size_t>(level)];
  candidates_.clear();
  fast_.detect(img, kEdgeThreshold, config_.fast_threshold, config_.fast_min_threshold, candidates_);
  const Area area{static_cast<float>(kEdgeThreshold), static_cast<float>(kEdgeThreshold),
                  static_cast<float>(img.cols - kEdgeThreshold), static_cast<float>(img.rows - kEdgeThreshold)};
  level_keys_[static_cast<size_t>(level)] =
      distribute_quadtree(candidates_, area, per_level_[static_cast<size_t>(level)]);
}

void OrbExtractor::extract(const cv::Mat& grey, Features& out) {
  if (grey.type() != CV_8UC1 || grey.size() != pyramid_[0].size())
    throw std::invalid_argument("ORB extractor: image is not " + std::to_string(pyramid_[0].cols) + "x" +
                                std::to_string(pyramid_[0].rows) + " grey");
  grey.copyTo(pyramid_[0]);
  for (size_t l = 1; l < pyramid_.size(); ++l)
    cv::resize(pyramid_[l - 1], pyramid_[l], pyramid_[l].size(), 0, 0, cv::INTER_LINEAR);
  out.keys.clear();
  out.descriptors.clear();
  for (int l = 0; l < levels_.count(); ++l) {
    detect(l);
    const size_t li = static_cast<size_t>(l);
    cv::GaussianBlur(pyramid_[li], smoothed_[li], cv::Size(7, 7), 2, 2, cv::BORDER_REFLECT_101);
    const float scale = static_cast<float>(levels_.scale[li]);
    for (cv::KeyPoint k : level_keys_[li]) {
      const int x = static_cast<int>(std::lround(k.pt.x)), y = static_cast<int>(std::lround(k.pt.y));
      k.angle = intensity_centroid_angle(pyramid_[li], x, y);
      Descriptor d;
      rotated_brief(smoothed_[li], x, y, k.angle, d);
      k.octave = l;
      k.size = static_cast<float>(kPatchSize) * scale;
      // Pixel centres: level pixel x covers finest-level pixels [x s, (x + 1) s), centre (x + 1/2) s - 1/2.
      k.pt = (k.pt + cv::Point2f(0.5f, 0.5f)) * scale - cv::Point2f(0.5f, 0.5f);
      out.keys.push_back(k);
      out.descriptors.push_back(d);
    }
  }
}

}  // namespace slamperf::sparse_orb
