// Monocular map initialisation from two views, ORB-SLAM2's way: features matched between a
// reference frame and the current one (descriptor, within a window around the reference
// position), a homography and a fundamental matrix estimated in parallel (RANSAC), each scored
// by its symmetric transfer error over all matches; the homography is chosen when its share of
// the two scores, R_H = S_H / (S_H + S_F), exceeds 0.45 (a plane or little parallax), the
// fundamental matrix otherwise. The chosen model is decomposed into its motion hypotheses; the
// one that triangulates clearly the most points in front of both cameras, reprojected within
// bounds, under enough parallax, wins. The map is scaled to a median depth of 1 in the reference.
#pragma once

#include "camera.h"
#include "feature_set.h"
#include "frame.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace slamperf::sparse_orb {

struct TwoViewSettings {
  double window = 100;          // px: search radius around the reference position
  int max_distance = 50;        // Hamming distance of an accepted match
  double ratio = 0.9;           // best below this share of the second best
  int min_matches = 100;        // fewer: the reference is replaced
  int min_triangulated = 50;    // good points a reconstruction needs
  double min_parallax_deg = 1;  // ... seen under at least this parallax
  double homography_ratio = 0.45;
  double sigma = 1;             // px, the position noise the scores assume at the finest level
  int ransac_iterations = 2000;
};

struct InitialMatch {
  int ref = 0, cur = 0;  // feature indices
};

struct TwoViewResult {
  bool ok = false;
  bool homography = false;  // the model chosen
  double score_ratio = 0;   // R_H
  int inliers = 0;          // of the chosen model
  int triangulated = 0;     // good points
  double parallax_deg = 0;  // ORB-SLAM2's measure: the 51st largest parallax among good points
  Eigen::Isometry3d T_cur_ref = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> points;  // per correspondence, in the reference camera
  std::vector<uint8_t> good;            // per correspondence: points[k] is a map point
  std::string reason;                   // why not ok
};

// ORB-SLAM2's SearchForInitialization: each reference feature's best current feature of the
// same pyramid level within the window, with a ratio test; each current feature used once.
std::vector<InitialMatch> match_for_initialisation(const Frame& ref, const Frame& cur, const TwoViewSettings& settings);

// The reconstruction from pinhole pixel correspondences (ref[k] with cur[k]; `sigma2[k]` the
// variance of both positions, px^2); the translation is scaled so that the median depth of the
// good points in the reference camera is 1.
TwoViewResult reconstruct_two_view(const Camera& camera, const std::vector<Eigen::Vector2d>& ref,
                                   const std::vector<Eigen::Vector2d>& cur, const std::vector<double>& sigma2,
                                   const TwoViewSettings& settings);

}  // namespace slamperf::sparse_orb
