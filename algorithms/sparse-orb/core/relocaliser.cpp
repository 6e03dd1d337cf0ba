#include "relocaliser.h"

#include "frame_pose.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <algorithm>
#include <limits>

namespace slamperf::sparse_orb {
namespace {

// ORB-SLAM2's bag-of-words search: Hamming 50 (its TH_LOW) and a 0.75 ratio to the second best.
constexpr int kMaxDistance = 50;
constexpr double kRatio = 0.75;
constexpr int kMinMatches = 15;  // descriptor matches worth a PnP
constexpr int kMinBaInliers = 10;
constexpr double kSameCorner2 = 8 * 8;  // px^2: features this close are one corner at two levels

// The ratio test compares a point's best feature with the best elsewhere: the same corner
// found at a neighbouring pyramid level is no ambiguity.
bool same_corner(const Frame& frame, size_t a, size_t b) {
  const double du = frame.points[a].x - frame.points[b].x, dv = frame.points[a].y - frame.points[b].y;
  return du * du + dv * dv < kSameCorner2;
}

}  // namespace

bool solve_pnp_ransac(const std::vector<cv::Point3d>& world, const std::vector<cv::Point2d>& pixels,
                      const Camera& camera, const PnpRansacSettings& settings, Eigen::Isometry3d& T_cw,
                      std::vector<int>& inliers) {
  inliers.clear();
  if (world.size() != pixels.size() || world.size() < static_cast<size_t>(std::max(settings.min_inliers, 6)))
    return false;
  const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  try {
    if (!cv::solvePnPRansac(world, pixels, K, cv::noArray(), rvec, tvec, false, settings.iterations,
                            static_cast<float>(settings.reprojection_error), settings.confidence, inliers,
                            cv::SOLVEPNP_AP3P))
      return false;
    if (inliers.size() < static_cast<size_t>(settings.min_inliers)) return false;
    // OpenCV refines the winning hypothesis by EPnP on its inliers; Levenberg-Marquardt on the
    // reprojection error finishes it.
    std::vector<cv::Point3d> w;
    std::vector<cv::Point2d> p;
    for (int i : inliers) {
      w.push_back(world[static_cast<size_t>(i)]);
      p.push_back(pixels[static_cast<size_t>(i)]);
    }
    cv::solvePnPRefineLM(w, p, K, cv::noArray(), rvec, tvec);
  } catch (const cv::Exception&) {
    return false;  // a degenerate set of correspondences
  }
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  cv::cv2eigen(R, Re);
  if (!Re.allFinite()) return false;
  T_cw = Eigen::Isometry3d::Identity();
  T_cw.linear() = Eigen::Quaterniond(Re).normalized().toRotationMatrix();
  T_cw.translation() = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return T_cw.translation().allFinite();
}

Relocaliser::Relocaliser(const TrackingConfig& config, const Camera& camera, const ScaleLevels& levels)
    : config_(config), camera_(camera), levels_(levels), matcher_(config, camera, levels) {
  solver_.iterations = config.pose_iterations;
}

void Relocaliser::clear(Frame& frame, Map& map) {
  for (size_t i = 0; i < frame.size(); ++i) {
    if (frame.map_point[i] >= 0) map.points[static_cast<size_t>(frame.map_point[i])].last_matched_frame = -1;
    frame.map_point[i] = -1;
    frame.outlier[i] = 0;
  }
}

void Relocaliser::drop_outliers(Frame& frame, Map& map) {
  for (size_t i = 0; i < frame.size(); ++i)
    if (frame.outlier[i]) {
      map.points[static_cast<size_t>(frame.map_point[i])].last_matched_frame = -1;
      frame.map_point[i] = -1;
      frame.outlier[i] = 0;
    }
}

int Relocaliser::nearest_feature(const MapPoint& p, const Frame& frame, int& distance) const {
  int best = std::numeric_limits<int>::max(), second = best, best_feature = -1;
  for (size_t i = 0; i < frame.size(); ++i) {
    if (frame.points[i].x < 0) continue;  // undistorted out of the image
    const int d = hamming(p.descriptor, frame.features.descriptors[i]);
    if (d < best) {
      if (best_feature < 0 || !same_corner(frame, static_cast<size_t>(best_feature), i)) second = best;
      best = d;
      best_feature = static_cast<int>(i);
    } else if (d < second && !same_corner(frame, static_cast<size_t>(best_feature), i)) {
      second = d;
    }
  }
  if (best_feature < 0 || best > kMaxDistance || best > kRatio * second) return -1;
  distance = best;
  return best_feature;
}

void Relocaliser::start(const Map& map) {
  ++stamp_;
  point_stamp_.resize(map.points.size(), -1);
  point_feature_.resize(map.points.size(), -1);
  point_distance_.resize(map.points.size(), 0);
}

int Relocaliser::match_points(const std::vector<int>& points, Frame& frame, Map& map, int frame_id) {
  const size_t n = frame.size();
  best_point_.assign(n, -1);
  best_distance_.assign(n, std::numeric_limits<int>::max());
  for (int id : points) {
    const size_t k = static_cast<size_t>(id);
    if (map.points[k].bad) continue;
    // The newest keyframes share most of their points: each is matched once per frame.
    if (point_stamp_[k] != stamp_) {
      point_stamp_[k] = stamp_;
      point_feature_[k] = nearest_feature(map.points[k], frame, point_distance_[k]);
    }
    if (point_feature_[k] < 0) continue;
    const size_t f = static_cast<size_t>(point_feature_[k]);
    if (point_distance_[k] < best_distance_[f]) {
      best_distance_[f] = point_distance_[k];
      best_point_[f] = id;
    }
  }
  int matches = 0;
  for (size_t i = 0; i < n; ++i) {
    const int id = best_point_[i];
    if (id < 0 || map.points[static_cast<size_t>(id)].last_matched_frame == frame_id) continue;
    frame.map_point[i] = id;
    map.points[static_cast<size_t>(id)].last_matched_frame = frame_id;
    ++matches;
  }
  return matches;
}

int Relocaliser::optimise(Frame& frame, const Map& map) {
  return optimise_frame_pose(frame, map, camera_, levels_, solver_, kMinBaInliers, observations_, observed_feature_);
}

void Relocaliser::points_around(const Map& map, size_t k) {
  candidates_.clear();
  seen_.assign(map.points.size(), 0);
  const size_t half = static_cast<size_t>(config_.local_window) / 2;
  const size_t first = k > half ? k - half : 0;
  const size_t last = std::min(map.keyframes.size() - 1, k + half);
  for (size_t j = first; j <= last; ++j)
    for (int id : map.keyframes[j].points) {
      const size_t i = static_cast<size_t>(id);
      if (seen_[i] || map.points[i].bad) continue;
      seen_[i] = 1;
      candidates_.push_back(id);
    }
}

int Relocaliser::locate(const std::vector<int>& points, size_t around, Frame& frame, Map& map, int frame_id) {
  clear(frame, map);
  const int matches = match_points(points, frame, map, frame_id);
  if (matches < kMinMatches) return 0;
  world_.clear();
  pixels_.clear();
  feature_of_.clear();
  for (size_t i = 0; i < frame.size(); ++i) {
    if (frame.map_point[i] < 0) continue;
    const Eigen::Vector3d& x = map.points[static_cast<size_t>(frame.map_point[i])].position;
    world_.emplace_back(x.x(), x.y(), x.z());
    pixels_.emplace_back(frame.points[i].x, frame.points[i].y);
    feature_of_.push_back(static_cast<int>(i));
  }
  Eigen::Isometry3d T;
  const bool solved = solve_pnp_ransac(world_, pixels_, camera_, ransac_, T, kept_);
  if (!solved) return 0;
  // Only RANSAC's inliers go on to the BA.
  frame.T_cw = T;
  for (int i : feature_of_) frame.outlier[static_cast<size_t>(i)] = 1;
  for (int j : kept_) frame.outlier[static_cast<size_t>(feature_of_[static_cast<size_t>(j)])] = 0;
  drop_outliers(frame, map);
  if (optimise(frame, map) < kMinBaInliers) return 0;
  drop_outliers(frame, map);
  // More points by projection from the pose found, then the final BA.
  points_around(map, around);
  matcher_.match_local_map(candidates_, frame, map, frame_id);
  const int inliers = optimise(frame, map);
  return inliers >= config_.reloc_min_inliers ? inliers : 0;
}

int Relocaliser::relocalise(Frame& frame, Map& map, int frame_id) {
  start(map);
  const size_t count = map.keyframes.size();
  const size_t tries = std::min(count, static_cast<size_t>(config_.reloc_keyframes));
  for (size_t t = 0; t < tries; ++t) {
    const size_t k = count - 1 - t;
    if (const int inliers = locate(map.keyframes[k].points, k, frame, map, frame_id); inliers > 0) return inliers;
  }
  clear(frame, map);
  return 0;
}

int Relocaliser::track_reference(const Frame& reference, Frame& frame, Map& map, int frame_id) {
  start(map);
  reference_points_.clear();
  for (size_t i = 0; i < reference.size(); ++i)
    if (reference.map_point[i] >= 0 && !reference.outlier[i]) reference_points_.push_back(reference.map_point[i]);
  if (map.keyframes.empty()) return 0;
  const int inliers = locate(reference_points_, map.keyframes.size() - 1, frame, map, frame_id);
  if (inliers == 0) clear(frame, map);
  return inliers;
}

}  // namespace slamperf::sparse_orb
