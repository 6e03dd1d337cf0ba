#include "stereo_matcher.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace slamperf::sparse_orb {
namespace {

constexpr int kPatchHalf = 5;    // 11x11 patch
constexpr int kSearchHalf = 5;   // +-5 px at the feature's level around the descriptor match
constexpr double kBandSigmas = 2;  // row band: +-2 px x the right feature's scale
constexpr double kCostOutlierFactor = 1.5 * 1.4;  // times the median patch cost

// Sum of absolute differences of the patches centred at (ul, v) and (ur, v), each taken
// relative to its mean so that a brightness offset between the cameras cancels.
int patch_sum(const cv::Mat& image, int u, int v) {
  int sum = 0;
  for (int dy = -kPatchHalf; dy <= kPatchHalf; ++dy) {
    const uint8_t* p = image.ptr<uint8_t>(v + dy) + u;
    for (int dx = -kPatchHalf; dx <= kPatchHalf; ++dx) sum += p[dx];
  }
  return sum;
}

int patch_cost(const cv::Mat& left, const cv::Mat& right, int ul, int ur, int v) {
  constexpr int kArea = (2 * kPatchHalf + 1) * (2 * kPatchHalf + 1);
  // Differences in units of 1/kArea grey levels: integer arithmetic without rounding.
  const int offset = patch_sum(left, ul, v) - patch_sum(right, ur, v);
  int cost = 0;
  for (int dy = -kPatchHalf; dy <= kPatchHalf; ++dy) {
    const uint8_t* l = left.ptr<uint8_t>(v + dy) + ul;
    const uint8_t* r = right.ptr<uint8_t>(v + dy) + ur;
    for (int dx = -kPatchHalf; dx <= kPatchHalf; ++dx) cost += std::abs((l[dx] - r[dx]) * kArea - offset);
  }
  return cost;
}

}  // namespace

StereoMatcher::StereoMatcher(const StereoMatchSettings& settings, const Camera& rectified, const ScaleLevels& levels)
    : settings_(settings), camera_(rectified), levels_(levels),
      max_disparity_(settings.max_disparity > 0 ? settings.max_disparity : rectified.fx) {
  rows_.resize(static_cast<size_t>(rectified.height));
}

void StereoMatcher::build_pyramid(const cv::Mat& image, std::vector<cv::Mat>& pyramid) const {
  pyramid.resize(static_cast<size_t>(levels_.count()));
  image.copyTo(pyramid[0]);
  for (int l = 1; l < levels_.count(); ++l) {
    const double s = levels_.inv_scale[static_cast<size_t>(l)];
    const cv::Size size(cvRound(image.cols * s), cvRound(image.rows * s));
    cv::resize(pyramid[static_cast<size_t>(l - 1)], pyramid[static_cast<size_t>(l)], size, 0, 0, cv::INTER_LINEAR);
  }
}

int StereoMatcher::match(const Features& right_features, const cv::Mat& left, const cv::Mat& right, Frame& frame) {
  const size_t n = frame.size();
  frame.depth.assign(n, -1.f);
  frame.u_right.assign(n, -1.f);
  for (auto& row : rows_) row.clear();
  const int height = camera_.height;
  for (size_t j = 0; j < right_features.keys.size(); ++j) {
    const cv::KeyPoint& k = right_features.keys[j];
    const double r = kBandSigmas * levels_.scale[static_cast<size_t>(k.octave)];
    const int y0 = std::max(0, static_cast<int>(std::ceil(k.pt.y - r)));
    const int y1 = std::min(height - 1, static_cast<int>(std::floor(k.pt.y + r)));
    for (int y = y0; y <= y1; ++y) rows_[static_cast<size_t>(y)].push_back(static_cast<int>(j));
  }
  build_pyramid(left, left_pyramid_);
  build_pyramid(right, right_pyramid_);
  costs_.clear();

  for (size_t i = 0; i < n; ++i) {
    const cv::KeyPoint& kl = frame.features.keys[i];
    const int row = static_cast<int>(std::lround(kl.pt.y));
    if (row < 0 || row >= height) continue;
    const double ul = kl.pt.x;
    const double min_u = ul - max_disparity_, max_u = ul;
    int best = settings_.max_distance + 1, best_j = -1;
    for (int j : rows_[static_cast<size_t>(row)]) {
      const cv::KeyPoint& kr = right_features.keys[static_cast<size_t>(j)];
      if (kr.octave < kl.octave - 1 || kr.octave > kl.octave + 1) continue;
      if (kr.pt.x < min_u || kr.pt.x > max_u) continue;
      const int d = hamming(frame.features.descriptors[i], right_features.descriptors[static_cast<size_t>(j)]);
      if (d < best) {
        best = d;
        best_j = j;
      }
    }
    if (best_j < 0) continue;

    // Sub-pixel refinement at the left feature's level.
    const size_t level = static_cast<size_t>(kl.octave);
    if (level >= left_pyramid_.size()) continue;
    const double inv_scale = levels_.inv_scale[level];
    const cv::Mat& L = left_pyramid_[level];
    const cv::Mat& R = right_pyramid_[level];
    // Level coordinates of a finest-level position (pixel centres map as the pyramid's
    // resampling maps them).
    const auto to_level = [inv_scale](double x) { return static_cast<int>(std::lround((x + 0.5) * inv_scale - 0.5)); };
    const int sul = to_level(ul), sv = to_level(kl.pt.y);
    const int sur0 = to_level(right_features.keys[static_cast<size_t>(best_j)].pt.x);
    if (sv - kPatchHalf < 0 || sv + kPatchHalf >= L.rows || sul - kPatchHalf < 0 || sul + kPatchHalf >= L.cols) continue;
    if (sur0 - kSearchHalf - kPatchHalf < 0 || sur0 + kSearchHalf + kPatchHalf >= R.cols) continue;
    int costs[2 * kSearchHalf + 1];
    int best_cost = -1, best_step = 0;
    for (int step = -kSearchHalf; step <= kSearchHalf; ++step) {
      const int c = patch_cost(L, R, sul, sur0 + step, sv);
      costs[step + kSearchHalf] = c;
      if (best_cost < 0 || c < best_cost) {
        best_cost = c;
        best_step = step;
      }
    }
    if (best_step == -kSearchHalf || best_step == kSearchHalf) continue;  // minimum not bracketed
    const double c1 = costs[best_step + kSearchHalf - 1], c2 = costs[best_step + kSearchHalf],
                 c3 = costs[best_step + kSearchHalf + 1];
    // Sums of absolute differences grow linearly off the minimum: fit a symmetric V (a
    // parabola through them is biased towards whole pixels).
    const double rise = std::max(c1, c3) - c2;
    if (!(rise > 0)) continue;
    const double delta = (c1 - c3) / (2 * rise);
    if (delta < -1 || delta > 1) continue;
    // The disparity of the patches at this level, scaled to the finest: it does not depend on
    // how level and finest coordinates are offset against each other.
    // A point at (or beyond) infinity has no depth to give.
    const double disparity = levels_.scale[level] * (sul - (sur0 + best_step + delta));
    if (!(disparity > 0) || disparity >= max_disparity_) continue;
    frame.depth[i] = static_cast<float>(camera_.bf / disparity);
    frame.u_right[i] = static_cast<float>(ul - disparity);
    costs_.emplace_back(best_cost, static_cast<int>(i));
  }
  if (costs_.empty()) return 0;
  const auto mid = costs_.begin() + static_cast<std::ptrdiff_t>(costs_.size() / 2);
  std::nth_element(costs_.begin(), mid, costs_.end());
  const double limit = kCostOutlierFactor * mid->first;
  int kept = 0;
  for (const auto& [cost, i] : costs_) {
    if (cost > limit) {
      frame.depth[static_cast<size_t>(i)] = -1.f;
      frame.u_right[static_cast<size_t>(i)] = -1.f;
    } else {
      ++kept;
    }
  }
  return kept;
}

}  // namespace slamperf::sparse_orb
