#include "sparse_config.h"

#include <stdexcept>
#include <string>

namespace slamperf::sparse_orb {

void declare_parameters(const Host& host) {
  host.declare_int("n-features", "ORB features per frame over all pyramid levels", 1000, 50, 20000);
  host.declare_int("levels", "image pyramid levels", 8, 1, 16);
  host.declare_double("scale-factor", "scale between consecutive pyramid levels", "1.2", 1.05, 2.0);
  host.declare_int("fast-threshold", "FAST threshold of a grid cell", 20, 1, 254);
  host.declare_int("fast-min-threshold", "FAST threshold where a cell finds nothing at fast-threshold",
                   7, 1, 254);
  host.declare_int("match-max-distance", "largest Hamming distance of a projection match", 100, 0, 256);
  host.declare_double("match-ratio", "local-map matches: best distance below this share of the second best",
                      "0.8", 0.1, 1.0);
  host.declare_double("last-frame-radius", "search radius around the predicted position, previous frame's "
                      "points [px at the finest level]", "7", 1, 200);
  host.declare_double("local-map-radius", "search radius for the local map's points [px at the finest level]",
                      "3", 1, 200);
  host.declare_double("keyframe-ratio", "new keyframe when tracked points fall below this share of the "
                      "reference keyframe's", "0.75", 0.0, 1.0);
  host.declare_int("keyframe-max-frames", "new keyframe at the latest after this many frames", 30, 1, 100000);
  host.declare_int("local-window", "keyframes (the newest) whose points form the local map", 10, 1, 1000);
  host.declare_int("pose-iterations", "Levenberg-Marquardt iterations per round of the motion-only BA", 10, 1, 100);
  host.declare_double("virtual-baseline", "baseline of the RGB-D virtual stereo pair [m]", "0.08", 0.001, 10);
  host.declare_int("stereo-match-distance", "stereo: largest Hamming distance of a left-right match", 75, 0, 256);
  host.declare_double("stereo-max-disparity", "stereo: largest disparity searched [px]; 0: the focal length "
                      "(depth down to one baseline)", "0", 0, 10000);
  host.declare_double("depth-threshold", "close points are nearer than this many baselines", "40", 1, 10000);
  host.declare_int("reloc-keyframes", "relocalisation: the newest keyframes a lost frame is matched with", 20, 1, 1000);
  host.declare_int("reloc-min-inliers", "relocalisation: inliers that accept a pose", 50, 10, 10000);
  host.declare_int("reloc-frames", "lost frames relocalisation is tried on before the map re-anchors at the "
                   "predicted pose (0: at once)", 30, 0, 1000000);
  host.declare_string("cloud-file", "PLY file name (in the output dir) of the sparse map, written after the run; "
                      "empty: none", "sparse-orb-map.ply");
  host.declare_int("ba-window", "local BA: covisible keyframes optimised with each new keyframe", 10, 1, 100);
  host.declare_int("threads", "2: local BA runs in a mapping thread beside tracking; 1: inline in the frame, "
                   "every run the same", 2, 1, 2);
  host.declare_int("mono-ba-window", "local BA, monocular input: covisible keyframes optimised with each new "
                   "keyframe", 40, 1, 200);
  host.declare_int("fuse-window", "point fusion, stereo and RGB-D: the newest keyframes whose points are merged "
                   "with a new keyframe's duplicates or join its unmatched features; 0: no fusion", 0, 0, 1000);
  host.declare_int("mono-fuse-window", "point fusion, monocular input: the same", 20, 0, 1000);
  host.declare_int("mono-triangulation-keyframes", "monocular input: the newest earlier keyframes a new keyframe "
                   "triangulates its unmatched features against", 3, 1, 20);
  host.declare_int("ba-iterations", "local BA: Levenberg-Marquardt iterations (the first round has half); "
                   "0: no local BA", 10, 0, 100);
  host.declare_double("ba-disparity-sigma", "local BA: sigma of a disparity (u - u_R), as a share of its "
                      "keypoint's", "0.2", 0.01, 10);
}

Config read_config(const Host& host) {
  Config c;
  ExtractorConfig& e = c.extractor;
  e.features = static_cast<int>(host.get_int("n-features"));
  e.levels = static_cast<int>(host.get_int("levels"));
  e.scale_factor = host.get_double("scale-factor");
  e.fast_threshold = static_cast<int>(host.get_int("fast-threshold"));
  e.fast_min_threshold = static_cast<int>(host.get_int("fast-min-threshold"));
  if (e.fast_min_threshold > e.fast_threshold)
    throw std::invalid_argument("parameter 'fast-min-threshold' (" + std::to_string(e.fast_min_threshold) +
                                ") must not exceed 'fast-threshold' (" + std::to_string(e.fast_threshold) + ")");
  TrackingConfig& t = c.tracking;
  t.match_max_distance = static_cast<int>(host.get_int("match-max-distance"));
  t.match_ratio = host.get_double("match-ratio");
  t.last_frame_radius = host.get_double("last-frame-radius");
  t.local_map_radius = host.get_double("local-map-radius");
  t.keyframe_ratio = host.get_double("keyframe-ratio");
  t.keyframe_max_frames = static_cast<int>(host.get_int("keyframe-max-frames"));
  t.local_window = static_cast<int>(host.get_int("local-window"));
  t.pose_iterations = static_cast<int>(host.get_int("pose-iterations"));
  t.virtual_baseline = host.get_double("virtual-baseline");
  t.depth_threshold = host.get_double("depth-threshold");
  t.reloc_keyframes = static_cast<int>(host.get_int("reloc-keyframes"));
  t.reloc_min_inliers = static_cast<int>(host.get_int("reloc-min-inliers"));
  t.reloc_frames = static_cast<int>(host.get_int("reloc-frames"));
  t.ba_window = static_cast<int>(host.get_int("ba-window"));
  t.mono_ba_window = static_cast<int>(host.get_int("mono-ba-window"));
  t.threads = static_cast<int>(host.get_int("threads"));
  t.fuse_window = static_cast<int>(host.get_int("fuse-window"));
  t.mono_fuse_window = static_cast<int>(host.get_int("mono-fuse-window"));
  t.mono_triangulation_keyframes = static_cast<int>(host.get_int("mono-triangulation-keyframes"));
  t.ba_iterations = static_cast<int>(host.get_int("ba-iterations"));
  t.ba_disparity_sigma = host.get_double("ba-disparity-sigma");
  c.stereo.max_distance = static_cast<int>(host.get_int("stereo-match-distance"));
  c.stereo.max_disparity = host.get_double("stereo-max-disparity");
  c.cloud_file = host.get_string("cloud-file");
  if (c.cloud_file.find('/') != std::string::npos || c.cloud_file == "." || c.cloud_file == "..")
    throw std::invalid_argument("parameter 'cloud-file' must be a plain file name (or empty for none), not '" +
                                c.cloud_file + "'");
  return c;
}

}  // namespace slamperf::sparse_orb
