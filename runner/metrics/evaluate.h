// Trajectory accuracy as evo computes it (association, Umeyama alignment, APE, RPE), plus the
// KITTI devkit's segment errors and SLAMBench's first-frame-aligned mean ATE. Pure math: the
// caller reads the files (runner/trajectory) and decides what to print.
// User-facing definitions (defaults, alignments, statistics): docs/eval.md.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "runner/metrics/statistics.h"
#include "runner/trajectory/trajectory.h"

namespace slamperf::metrics {

enum class Align { None, SE3, Sim3, Scale, Origin };
enum class RpeUnit { Frames, Metres };

Align parse_align(const std::string& name);        // none|se3|sim3|scale|origin (UsageError)
const char* align_name(Align align);
RpeUnit parse_rpe_unit(const std::string& name);   // frames|f|m|metres|meters (UsageError)
const char* rpe_unit_name(RpeUnit unit);

struct EvalOptions {
  Align align = Align::SE3;
  double t_max_diff = 0.01;   // s, evo's default; association accepts |dt| <= t_max_diff
  double t_offset = 0;        // s, added to the estimate's stamps
  double rpe_delta = 1;       // in rpe_unit
  RpeUnit rpe_unit = RpeUnit::Frames;
  bool rpe_all_pairs = false;
  bool kitti_segments = false;
};

struct AlignmentResult {
  Align type = Align::None;
  double scale = 1.0;
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();  // [c R | t; 0 1] applied to the estimate
};

struct RpeResult {
  std::size_t n = 0;  // pose pairs
  Statistics trans;   // m (or the estimate's unit)
  Statistics rot_deg;
};

struct KittiResult {
  double t_rel_percent = 0;
  double r_rel_deg_per_100m = 0;
  std::size_t segments = 0;
};

struct EvalResult {
  std::size_t n = 0;                  // matched pose pairs
  std::size_t ref_poses = 0;
  std::size_t est_poses = 0;
  // Estimate poses without a reference pose within t_max_diff, split by where they lie:
  std::size_t est_skipped_before_ref = 0;  // before the reference starts
  std::size_t est_skipped_after_ref = 0;   // after the reference ends (ground truth ends early)
  std::size_t est_skipped_in_gaps = 0;     // inside the reference's time span (gaps)
  AlignmentResult alignment;
  Statistics ape;                     // translation error [m] after alignment
  RpeResult rpe;
  std::optional<KittiResult> kitti;   // only when EvalOptions::kitti_segments
  double slambench_mean_ate = 0;      // mean (not RMSE) after first-pose alignment
};

// Throws UserError for: an empty trajectory, no matching stamps ("no matching timestamps with
// max diff X s and offset Y s"), a degenerate alignment (fewer than 2 singular values > eps),
// no RPE pair, or no KITTI segment when asked for.
EvalResult evaluate(const Trajectory& ref, const Trajectory& est, const EvalOptions& options);

// {"n", "alignment":{"type","scale","matrix"[16, row-major]}, "ape":{stats}, "rpe":{"n",
//  "trans":{stats},"rot_deg":{stats}}, ["kitti":{"t_rel_percent","r_rel_deg_per_100m",
//  "segments"}], "ref_poses", "est_poses", "est_skipped":{"before_ref","after_ref","in_gaps"},
//  "slambench_mean_ate"}; stats = {"rmse","mean","median","std","min","max"}.
nlohmann::json to_json(const EvalResult& result);

}  // namespace slamperf::metrics
