// The evaluation pipeline: associate → align → APE, RPE, KITTI segments, SLAMBench mean ATE.
#include "runner/metrics/evaluate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "runner/common/error.h"
#include "runner/metrics/alignment.h"
#include "runner/metrics/association.h"
#include "runner/metrics/kitti_segments.h"
#include "runner/metrics/pose_errors.h"

namespace slamperf::metrics {
namespace {

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Estimate poses that found no reference pose, by where they lie relative to the reference.
void count_skipped(const Trajectory& ref, const Trajectory& est, const Association& a,
                   const EvalOptions& options, EvalResult& result) {
  std::vector<bool> matched(est.size(), false);
  for (std::size_t j : a.est_index) matched[j] = true;
  const auto [ref_first, ref_last] = std::minmax_element(ref.stamps_ns.begin(), ref.stamps_ns.end());
  const bool indexed = est.stamp_kind == StampKind::FrameIndex;
  const double tolerance = indexed ? 0.0 : options.t_max_diff;
  const std::vector<double> ref_s = stamps_seconds(ref);
  const std::vector<double> est_s = stamps_seconds(est);
  const double first = ref_s[static_cast<std::size_t>(ref_first - ref.stamps_ns.begin())];
  const double last = ref_s[static_cast<std::size_t>(ref_last - ref.stamps_ns.begin())];
  for (std::size_t j = 0; j < est.size(); ++j) {
    if (matched[j]) continue;
    const double t = est_s[j] + options.t_offset;
    if (t < first - tolerance) ++result.est_skipped_before_ref;
    else if (t > last + tolerance) ++result.est_skipped_after_ref;
    else ++result.est_skipped_in_gaps;
  }
}

void validate(const EvalOptions& options) {
  if (!(options.t_max_diff >= 0) || !std::isfinite(options.t_max_diff))
    throw UsageError("--t-max-diff must be a finite number >= 0, got " + format_number(options.t_max_diff));
  if (!std::isfinite(options.t_offset))
    throw UsageError("--t-offset must be finite");
  if (!(options.rpe_delta > 0) || !std::isfinite(options.rpe_delta))
    throw UsageError("--rpe-delta must be > 0, got " + format_number(options.rpe_delta));
  if (options.rpe_unit == RpeUnit::Frames && options.rpe_delta != std::floor(options.rpe_delta))
    throw UsageError("--rpe-delta in frames must be a whole number, got " + format_number(options.rpe_delta));
}

}  // namespace

Align parse_align(const std::string& name) {
  if (name == "none") return Align::None;
  if (name == "se3") return Align::SE3;
  if (name == "sim3") return Align::Sim3;
  if (name == "scale") return Align::Scale;
  if (name == "origin") return Align::Origin;
  throw UsageError("unknown alignment '" + name + "' (valid: none, se3, sim3, scale, origin)");
}

const char* align_name(Align align) {
  switch (align) {
    case Align::None: return "none";
    case Align::SE3: return "se3";
    case Align::Sim3: return "sim3";
    case Align::Scale: return "scale";
    case Align::Origin: return "origin";
  }
  return "?";
}

RpeUnit parse_rpe_unit(const std::string& name) {
  if (name == "frames" || name == "f") return RpeUnit::Frames;
  if (name == "m" || name == "metres" || name == "meters") return RpeUnit::Metres;
  throw UsageError("unknown RPE unit '" + name + "' (valid: frames, m)");
}

const char* rpe_unit_name(RpeUnit unit) { return unit == RpeUnit::Frames ? "frames" : "m"; }

EvalResult evaluate(const Trajectory& ref, const Trajectory& est, const EvalOptions& options) {
  validate(options);
  if (ref.empty()) throw UserError("the reference trajectory has no poses");
  if (est.empty()) throw UserError("the estimated trajectory has no poses");
  const Association a = associate_evo(ref, est, options.t_max_diff, options.t_offset);
  if (a.size() == 0) {
    if (ref.stamp_kind == StampKind::FrameIndex)
      throw UserError("no matching frame indices between reference and estimate (offset " +
                      format_number(options.t_offset) + ")");
    throw UserError("no matching timestamps with max diff " + format_number(options.t_max_diff) +
                    " s and offset " + format_number(options.t_offset) + " s");
  }
  EvalResult result;
  result.n = a.size();
  result.ref_poses = ref.size();
  result.est_poses = est.size();
  count_skipped(ref, est, a, options, result);

  Poses q(a.size()), p(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    q[k] = ref.poses[a.ref_index[k]];
    p[k] = est.poses[a.est_index[k]];
  }
  result.slambench_mean_ate = slambench_mean_ate(q, p);
  result.alignment = align_estimate(q, p, options.align);
  result.ape = compute_statistics(ape_translation_errors(q, p));

  const IndexPairs pairs = rpe_pairs(p, options.rpe_delta, options.rpe_unit, options.rpe_all_pairs);
  if (pairs.empty())
    throw UserError("no RPE pose pair with delta " + format_number(options.rpe_delta) + " " +
                    rpe_unit_name(options.rpe_unit) + " among the " + std::to_string(a.size()) +
                    " matched poses");
  const RpeErrors rpe = rpe_errors(q, p, pairs);
  result.rpe.n = pairs.size();
  result.rpe.trans = compute_statistics(rpe.trans);
  result.rpe.rot_deg = compute_statistics(rpe.rot_deg);

  if (options.kitti_segments) {
    const auto segments = kitti_segment_errors(q, p);
    if (segments.empty())
      throw UserError("no KITTI segment: the matched reference path is shorter than 100 m");
    const KittiSummary summary = kitti_summary(segments);
    result.kitti = KittiResult{summary.t_rel_percent, summary.r_rel_deg_per_100m, segments.size()};
  }
  return result;
}

nlohmann::json to_json(const EvalResult& result) {
  nlohmann::json matrix = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) matrix.push_back(result.alignment.matrix(r, c));
  nlohmann::json j = {
      {"n", result.n},
      {"alignment",
       {{"type", align_name(result.alignment.type)},
        {"scale", result.alignment.scale},
        {"matrix", matrix}}},
      {"ape", to_json(result.ape)},
      {"rpe",
       {{"n", result.rpe.n},
        {"trans", to_json(result.rpe.trans)},
        {"rot_deg", to_json(result.rpe.rot_deg)}}},
  };
  if (result.kitti)
    j["kitti"] = {{"t_rel_percent", result.kitti->t_rel_percent},
                  {"r_rel_deg_per_100m", result.kitti->r_rel_deg_per_100m},
                  {"segments", result.kitti->segments}};
  j["ref_poses"] = result.ref_poses;
  j["est_poses"] = result.est_poses;
  j["est_skipped"] = {{"before_ref", result.est_skipped_before_ref},
                      {"after_ref", result.est_skipped_after_ref},
                      {"in_gaps", result.est_skipped_in_gaps}};
  j["slambench_mean_ate"] = result.slambench_mean_ate;
  return j;
}

}  // namespace slamperf::metrics
