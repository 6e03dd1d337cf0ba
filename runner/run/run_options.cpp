#include "runner/run/run_options.h"

#include <cmath>
#include <cstdio>

#include "runner/common/error.h"
#include "runner/run/providers/provider_table.h"

namespace po = boost::program_options;

namespace slamperf::run {
namespace {

// A year: the watchdog works in int64 nanoseconds, and no frame takes longer.
constexpr double kMaxFrameTimeoutS = 365.0 * 24 * 3600;

std::string format_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

void declare_run_options(po::options_description& options, RunOptions& v) {
  options.add_options()
      ("input,i", po::value(&v.input)->value_name("file|dir"),
       "dataset container, or a TUM / EuRoC / ICL-NUIM directory (converted once, cached)")
      ("algorithm,a", po::value(&v.algorithms)->composing()->value_name("name[=alias]"),
       "plugin name on the plugin path or path to a .so; repeat for several")
      ("param,p", po::value(&v.params)->composing()->value_name("alias.name=value"),
       "parameter of one algorithm (see slamperf params <algo>)")
      ("sensors", po::value(&v.sensors)->composing()->value_name("alias=name[,name...]"),
       "the dataset sensors one algorithm gets (names as slamperf info lists them), e.g. orb=cam0 for "
       "monocular on a stereo sequence; default: the first of its sensor sets the dataset offers")
      ("frames", po::value(&v.frames)->value_name("N"), "process at most N frames")
      ("start", po::value(&v.start)->value_name("K"), "start at frame K (default 0)")
      ("realtime", po::bool_switch(&v.realtime), "feed frames at dataset rate, dropping frames that are late")
      ("preload", po::bool_switch(&v.preload), "read all frames into memory before the run (default: prefetch thread)")
      ("frame-timeout", po::value(&v.frame_timeout_s)->value_name("S"),
       "kill an algorithm that spends more than S seconds in one call (default 60, 0 = never)")
      ("log-frames", po::bool_switch(&v.log_frames), "print the per-frame table to stdout")
      ("progress", po::bool_switch(&v.progress),
       "show the progress line on stderr even when it is not a terminal (slamperf remote streams it)")
      ("output,o", po::value(&v.output)->value_name("dir"), "result directory (default: slamperf-results)")
      ("overwrite", po::bool_switch(&v.overwrite),
       "replace the result directory when it holds an earlier run (only one slamperf run wrote)");
  po::options_description board_group("measurement: board");
  BoardContext::add_options(board_group);
  options.add(board_group);
  for (const auto& provider : measurement_providers()) {
    po::options_description group(std::string("measurement: ") + provider.name);
    provider.add_options(group);
    if (!group.options().empty()) options.add(group);
  }
}

void check_run_options(const RunOptions& v, const po::variables_map& vm) {
  if (v.input.empty()) throw UsageError("no input given (-i <file|dir>)");
  if (v.algorithms.empty()) throw UsageError("no algorithm given (-a <plugin>)");
  if (vm.count("frames") && v.frames <= 0)
    throw UsageError("--frames must be >= 1 (got " + std::to_string(v.frames) + ")");
  if (v.start < 0) throw UsageError("--start must be >= 0 (got " + std::to_string(v.start) + ")");
  // nan and inf would pass a plain `< 0` test and silently disable the watchdog.
  if (!std::isfinite(v.frame_timeout_s) || v.frame_timeout_s < 0 || v.frame_timeout_s > kMaxFrameTimeoutS)
    throw UsageError("--frame-timeout must be a number of seconds from 0 (never) to " +
                     std::to_string(static_cast<int64_t>(kMaxFrameTimeoutS)) + " (got " +
                     format_number(v.frame_timeout_s) + ")");
}

}  // namespace slamperf::run
