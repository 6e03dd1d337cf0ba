// Relocalisation of a frame tracking lost, after ORB-SLAM2 without its bag of words: the newest
// keyframes are tried in turn, newest first; a keyframe's map points are matched to the frame's
// features by descriptor alone (brute force, Hamming, ratio test), a pose is found from those
// matches by PnP in RANSAC, refined by the motion-only BA, and more points of the keyframes
// around it are matched by projection before a final BA. The pose is accepted with enough
// inliers.
#pragma once

#include "camera.h"
#include "frame.h"
#include "map.h"
#include "pose_optimizer.h"
#include "projection_matcher.h"
#include "sparse_config.h"

#include <opencv2/core.hpp>

#include <Eigen/Geometry>

#include <vector>

namespace slamperf::sparse_orb {

struct PnpRansacSettings {
  int iterations = 300;
  double reprojection_error = 4;  // px: a hypothesis' inlier gate
  double confidence = 0.99;
  int min_inliers = 10;           // fewer: no pose
};

// The world-to-camera pose that projects `world` points onto their pinhole `pixels` (the
// camera's intrinsics, no distortion), by OpenCV's PnP in RANSAC (AP3P hypotheses, refined on
// the inliers); `inliers` gets the indices of the correspondences it kept. False when no pose
// has settings.min_inliers inliers.
bool solve_pnp_ransac(const std::vector<cv::Point3d>& world, const std::vector<cv::Point2d>& pixels,
                      const Camera& camera, const PnpRansacSettings& settings, Eigen::Isometry3d& T_cw,
                      std::vector<int>& inliers);

class Relocaliser {
 public:
  Relocaliser(const TrackingConfig& config, const Camera& camera, const ScaleLevels& levels);

  // Tries to find `frame`'s pose in `map` (the frame indexed, with no matches); `frame_id` as
  // the tracker numbers frames. On success sets frame.T_cw, frame.map_point and frame.outlier
  // and returns the inliers; otherwise returns 0 and leaves the frame without matches (and
  // frame.T_cw undefined).
  int relocalise(Frame& frame, Map& map, int frame_id);
  // The same against the points `reference` (a frame just relocalised) tracked, with the
  // newest keyframes' points for the projection search: tracking without a prediction.
  int track_reference(const Frame& reference, Frame& frame, Map& map, int frame_id);

 private:
  // One attempt: descriptor matches of `points`, PnP, BA, the projection search over the
  // keyframes around keyframe `around`, BA; the inliers when enough, else 0.
  int locate(const std::vector<int>& points, size_t around, Frame& frame, Map& map, int frame_id);
  // Descriptor matches of `points` into `frame` (frame.map_point), a feature keeping the
  // nearest point; returns their number.
  int match_points(const std::vector<int>& points, Frame& frame, Map& map, int frame_id);
  // The feature nearest to `p` in Hamming distance when it passes the distance and ratio
  // tests (`distance` set), else -1.
  int nearest_feature(const MapPoint& p, const Frame& frame, int& distance) const;
  // A new frame: no point's nearest feature known yet.
  void start(const Map& map);
  // Motion-only BA over frame's matches from frame.T_cw; marks outliers, returns the inliers.
  int optimise(Frame& frame, const Map& map);
  // Unmatches the outliers of the last optimise() (their points may match again).
  void drop_outliers(Frame& frame, Map& map);
  void clear(Frame& frame, Map& map);
  // Points of the keyframes within the local window around keyframe `k`, each once.
  void points_around(const Map& map, size_t k);

  const TrackingConfig& config_;
  const Camera& camera_;
  const ScaleLevels& levels_;
  ProjectionMatcher matcher_;
  PoseSolverSettings solver_;
  PnpRansacSettings ransac_;
  std::vector<int> best_point_, best_distance_, candidates_, kept_, reference_points_;
  std::vector<uint8_t> seen_;
  std::vector<int> point_stamp_, point_feature_, point_distance_;  // per map point, this frame's match
  int stamp_ = 0;
  std::vector<cv::Point3d> world_;
  std::vector<cv::Point2d> pixels_;
  std::vector<int> feature_of_;
  std::vector<PoseObservation> observations_;
  std::vector<int> observed_feature_;
};

}  // namespace slamperf::sparse_orb
