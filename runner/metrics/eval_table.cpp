#include "runner/metrics/eval_table.h"

namespace slamperf::metrics {
namespace {

void print_row(std::FILE* out, const char* name, const Statistics& s, std::size_t n) {
  std::fprintf(out, "%-16s %6zu %12.9f %12.9f %12.9f %12.9f %12.9f %12.9f\n", name, n, s.rmse,
               s.mean, s.median, s.stddev, s.min, s.max);
}

}  // namespace

void print_eval_table(std::FILE* out, const EvalInputs& in, const EvalOptions& o,
                      const EvalResult& r) {
  std::fprintf(out, "reference  %s (%s, %zu poses)\n", in.ref_path.c_str(), in.ref_format.c_str(),
               r.ref_poses);
  std::fprintf(out, "estimate   %s (%s, %zu poses)\n", in.est_path.c_str(), in.est_format.c_str(),
               r.est_poses);
  std::fprintf(out, "matched    %zu pose pairs (max diff %g s, offset %g s)\n", r.n, o.t_max_diff,
               o.t_offset);
  std::fprintf(out, "skipped    %zu estimate poses without reference: %zu before it starts, %zu "
               "after it ends, %zu in gaps\n",
               r.est_skipped_before_ref + r.est_skipped_after_ref + r.est_skipped_in_gaps,
               r.est_skipped_before_ref, r.est_skipped_after_ref, r.est_skipped_in_gaps);
  std::fprintf(out, "alignment  %s, scale %.9f\n", align_name(r.alignment.type), r.alignment.scale);
  for (int row = 0; row < 3; ++row)
    std::fprintf(out, "           [%12.9f %12.9f %12.9f %12.9f]\n", r.alignment.matrix(row, 0),
                 r.alignment.matrix(row, 1), r.alignment.matrix(row, 2), r.alignment.matrix(row, 3));
  std::fprintf(out, "\n%-16s %6s %12s %12s %12s %12s %12s %12s\n", "metric", "n", "rmse", "mean",
               "median", "std", "min", "max");
  print_row(out, "APE [m]", r.ape, r.n);
  char rpe_trans[40], rpe_rot[40];
  std::snprintf(rpe_trans, sizeof rpe_trans, "RPE trans [m]");
  std::snprintf(rpe_rot, sizeof rpe_rot, "RPE rot [deg]");
  print_row(out, rpe_trans, r.rpe.trans, r.rpe.n);
  print_row(out, rpe_rot, r.rpe.rot_deg, r.rpe.n);
  std::fprintf(out, "(RPE: delta %g %s, %s)\n", o.rpe_delta, rpe_unit_name(o.rpe_unit),
               o.rpe_all_pairs ? "all pairs" : "consecutive pairs");
  if (r.kitti)
    std::fprintf(out, "\nKITTI      t_rel %.6f %%, r_rel %.6f deg/100 m (%zu segments)\n",
                 r.kitti->t_rel_percent, r.kitti->r_rel_deg_per_100m, r.kitti->segments);
  std::fprintf(out, "\nSLAMBench mean ATE (first-pose aligned): %.9f m\n", r.slambench_mean_ate);
}

}  // namespace slamperf::metrics
