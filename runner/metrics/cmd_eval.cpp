// `slamperf eval --ref <file> --est <file> [...]`: trajectory accuracy as evo computes it.
#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "runner/cli/command_registry.h"
#include "runner/common/bulk_heap.h"
#include "runner/common/error.h"
#include "runner/common/printable.h"
#include "runner/metrics/eval_table.h"
#include "runner/metrics/evaluate.h"
#include "runner/trajectory/trajectory_io.h"

namespace po = boost::program_options;

namespace slamperf::metrics {
namespace {

// The texts, their poses (128 bytes per pose of ~160 bytes of text) and the evaluation's copies.
std::size_t eval_heap_bytes(const std::string& ref_path, const std::string& est_path) {
  std::size_t text = 0;
  for (const std::string& path : {ref_path, est_path}) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec) text += static_cast<std::size_t>(size);
  }
  return 8 * text;
}

int run_eval(cli::Invocation& command) {
  command.usage("--ref <file> --est <file> [options]");
  command.about(
      "Absolute (APE) and relative (RPE) pose error with evo's semantics; optionally the KITTI\n"
      "devkit's segment errors. Formats: tum, kitti (12 or 13 columns), euroc (csv), log.");
  std::string ref_path, est_path, ref_format, est_format, align = "se3", rpe_unit = "frames";
  EvalOptions options;
  bool json = false;
  command.add_options()
      ("ref", po::value(&ref_path)->required(), "reference (ground-truth) trajectory file")
      ("est", po::value(&est_path)->required(), "estimated trajectory file")
      ("ref-format", po::value(&ref_format), "tum|kitti|euroc|log (default: guessed)")
      ("est-format", po::value(&est_format), "tum|kitti|euroc|log (default: guessed)")
      ("align", po::value(&align)->default_value("se3"), "none|se3|sim3|scale|origin")
      ("t-max-diff", po::value(&options.t_max_diff)->default_value(0.01),
       "max |dt| [s] of associated poses (inclusive, as evo)")
      ("t-offset", po::value(&options.t_offset)->default_value(0.0),
       "offset [s] added to the estimate's stamps")
      ("rpe-delta", po::value(&options.rpe_delta)->default_value(1.0), "RPE pose distance")
      ("rpe-unit", po::value(&rpe_unit)->default_value("frames"), "frames|m")
      ("rpe-all-pairs", po::bool_switch(&options.rpe_all_pairs), "all pairs (i, i+delta), not consecutive ones")
      ("kitti-segments", po::bool_switch(&options.kitti_segments),
       "KITTI devkit t_rel [%] and r_rel [deg/100 m] over 100..800 m segments")
      ("json", po::bool_switch(&json), "print one JSON object instead of the table");
  if (!command.parse()) return 0;
  options.align = parse_align(align);
  options.rpe_unit = parse_rpe_unit(rpe_unit);
  const TrajectoryFormat rf =
      ref_format.empty() ? guess_trajectory_format(ref_path) : parse_trajectory_format(ref_format);
  const TrajectoryFormat ef =
      est_format.empty() ? guess_trajectory_format(est_path) : parse_trajectory_format(est_format);
  reserve_bulk_heap(eval_heap_bytes(ref_path, est_path));
  const Trajectory ref = read_trajectory(ref_path, rf);
  const Trajectory est = read_trajectory(est_path, ef);
  for (const auto& [trajectory, path] : {std::pair{&ref, &ref_path}, std::pair{&est, &est_path}})
    if (const std::string warning = stamp_order_warning(*trajectory, *path); !warning.empty())
      std::fprintf(stderr, "slamperf eval: warning: %s\n", printable(warning).c_str());
  const EvalResult result = evaluate(ref, est, options);
  if (json) {
    std::printf("%s\n", to_json(result).dump().c_str());
  } else {
    print_eval_table(stdout, {ref_path, est_path, trajectory_format_name(rf), trajectory_format_name(ef)},
                     options, result);
  }
  return 0;
}

}  // namespace
}  // namespace slamperf::metrics

SLAMPERF_COMMAND("eval", "trajectory accuracy (APE, RPE, KITTI segments) as evo computes it",
                 slamperf::metrics::run_eval);
