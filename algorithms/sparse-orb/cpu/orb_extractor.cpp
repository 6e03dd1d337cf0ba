#include "orb_extractor.h"

#include "rotated_brief.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace slamperf::sparse_orb {

OrbExtractor::OrbExtractor(const ExtractorConfig& config, int width, int height)
    : config_(config), levels_(config, width, height) {
  for (int l = 0; l < levels_.count(); ++l) {
    pyramid_.emplace_back(levels_.size(l), CV_8UC1);
    smoothed_.emplace_back(levels_.size(l), CV_8UC1);
  }
  fast_.resize(pyramid_.size());
}

std::string OrbExtractor::describe() const {
  return "ORB on the CPU: " + std::to_string(config_.features) + " features, " + std::to_string(levels_.count()) +
         " levels x " + std::to_string(config_.scale_factor).substr(0, 4) + ", FAST " +
         std::to_string(config_.fast_threshold) + "/" + std::to_string(config_.fast_min_threshold);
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
    const size_t li = static_cast<size_t>(l);
    corners_.clear();
    fast_[li].detect(pyramid_[li], kEdgeThreshold, config_.fast_threshold, config_.fast_min_threshold, corners_);
    kept_.clear();
    levels_.distribute(l, corners_, kept_);
    blur_.apply(pyramid_[li], smoothed_[li]);
    for (const cv::KeyPoint& k : kept_) {
      const int x = static_cast<int>(std::lround(k.pt.x)), y = static_cast<int>(std::lround(k.pt.y));
      const float angle = intensity_centroid_angle(pyramid_[li], x, y);
      Descriptor d;
      rotated_brief(smoothed_[li], x, y, angle, d);
      out.keys.push_back(levels_.to_image(k, l, angle));
      out.descriptors.push_back(d);
    }
  }
}

}  // namespace slamperf::sparse_orb
