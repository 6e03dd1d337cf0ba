// The sparse feature SLAM's tunable parameters, declared once for every extraction back-end.
// Defaults follow ORB-SLAM2's RGB-D configuration (1000 features, 8 levels of 1.2, FAST 20
// falling back to 7, Hamming 100 for projection matches).
#pragma once

#include "stereo_matcher.h"

#include <slamperf/plugin.hpp>

#include <string>

namespace slamperf::sparse_orb {

struct ExtractorConfig {
  int features = 1000;        // per frame, over all levels
  int levels = 8;             // pyramid levels
  double scale_factor = 1.2;  // between consecutive levels
  int fast_threshold = 20;    // FAST threshold per cell ...
  int fast_min_threshold = 7; // ... and the fallback where a cell finds nothing
};

struct TrackingConfig {
  int match_max_distance = 100;       // Hamming distance of an accepted projection match
  double match_ratio = 0.8;           // best / second best distance when matching the local map
  double last_frame_radius = 7;       // search radius (px at level 0) around the predicted position
  double local_map_radius = 3;        // the same when matching the local map
  double keyframe_ratio = 0.75;       // new keyframe below this share of the reference keyframe's points
  int keyframe_max_frames = 30;       // ... or after this many frames
  int local_window = 10;              // keyframes whose points make the local map
  int pose_iterations = 10;           // Levenberg-Marquardt steps per motion-only BA round
  double virtual_baseline = 0.08;     // metres: RGB-D depth as a stereo disparity u_R = u - f b / d
  double depth_threshold = 40;        // close points: depth below this many baselines
  int reloc_keyframes = 20;           // relocalisation: newest keyframes tried
  int reloc_min_inliers = 50;         // ... inliers that accept a relocalised pose
  int reloc_frames = 30;              // lost frames relocalisation is tried on before the map re-anchors
  int ba_window = 10;                 // local BA: covisible keyframes optimised with a new keyframe
  int mono_ba_window = 40;            // ... the same for monocular input
  int fuse_window = 0;                // point fusion: newest keyframes fused into a new one; 0: none
  int mono_fuse_window = 20;          // ... the same for monocular input
  int mono_triangulation_keyframes = 3;  // monocular: earlier keyframes a new one triangulates against
  int threads = 2;                   // 2: local BA in a mapping thread; 1: inline, deterministic
  int ba_iterations = 10;             // local BA: Levenberg-Marquardt iterations; 0: none
  double ba_disparity_sigma = 0.2;    // local BA: the disparity's sigma, of the keypoint's
};

struct Config {
  std::string cloud_file = "sparse-orb-map.ply";  // the map's points, written in the output dir at the end
  ExtractorConfig extractor;
  TrackingConfig tracking;
  StereoMatchSettings stereo;
};

// Declares every parameter (the plugin's configure call).
void declare_parameters(const Host& host);
// Reads them back (init); throws std::invalid_argument naming the parameter when values
// contradict each other.
Config read_config(const Host& host);

}  // namespace slamperf::sparse_orb
