// `slamperf run`: benchmark one or several algorithm plugins on a dataset.
#include <unistd.h>

#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/command_registry.h"
#include "common/error.h"
#include "run/providers/provider_table.h"
#include "run/run_session.h"

namespace po = boost::program_options;

namespace {

// A year: the watchdog works in int64 nanoseconds, and no frame takes longer.
constexpr double kMaxFrameTimeoutS = 365.0 * 24 * 3600;

std::string format_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

int run_run(const slamperf::cli::Args& args) {
  using namespace slamperf;
  po::options_description desc(
      "usage: slamperf run -i <file|dir> -a <algo>[=alias] [-a ...] [-p <alias>.<param>=<value> ...] "
      "[options]\n\noptions");
  std::string input, output;
  std::vector<std::string> algorithms, params, sensors;
  int64_t frames = 0, start = 0;
  double timeout = 60;
  bool realtime = false, preload = false, log_frames = false, progress = false, overwrite = false, help = false;
  desc.add_options()
      ("help,h", po::bool_switch(&help), "show this help")
      ("input,i", po::value(&input)->value_name("file|dir"),
       "dataset container, or a TUM / EuRoC / ICL-NUIM directory (converted once, cached)")
      ("algorithm,a", po::value(&algorithms)->composing()->value_name("name[=alias]"),
       "plugin name on the plugin path or path to a .so; repeat for several")
      ("param,p", po::value(&params)->composing()->value_name("alias.name=value"),
       "parameter of one algorithm (see slamperf params <algo>)")
      ("sensors", po::value(&sensors)->composing()->value_name("alias=name[,name...]"),
       "the dataset sensors one algorithm gets (names as slamperf info lists them), e.g. orb=cam0 for "
       "monocular on a stereo sequence; default: the first of its sensor sets the dataset offers")
      ("frames", po::value(&frames)->value_name("N"), "process at most N frames")
      ("start", po::value(&start)->value_name("K"), "start at frame K (default 0)")
      ("realtime", po::bool_switch(&realtime), "feed frames at dataset rate, dropping frames that are late")
      ("preload", po::bool_switch(&preload), "read all frames into memory before the run (default: prefetch thread)")
      ("frame-timeout", po::value(&timeout)->value_name("S"),
       "kill an algorithm that spends more than S seconds in one call (default 60, 0 = never)")
      ("log-frames", po::bool_switch(&log_frames), "print the per-frame table to stdout")
      ("progress", po::bool_switch(&progress),
       "show the progress line on stderr even when it is not a terminal (slamperf remote streams it)")
      ("output,o", po::value(&output)->value_name("dir"), "result directory (default: slamperf-results)")
      ("overwrite", po::bool_switch(&overwrite),
       "replace the result directory when it holds an earlier run (only one slamperf run wrote)");
  po::options_description board_group("measurement: board");
  run::BoardContext::add_options(board_group);
  desc.add(board_group);
  for (const auto& provider : run::measurement_providers()) {
    po::options_description group(std::string("measurement: ") + provider.name);
    provider.add_options(group);
    if (!group.options().empty()) desc.add(group);
  }
  auto argv = cli::to_argv(args);
  po::variables_map vm;
  po::store(po::command_line_parser(static_cast<int>(args.size()), const_cast<char**>(argv.data()))
                .options(desc)
                .run(),
            vm);
  po::notify(vm);
  if (help) {
    std::cout << desc << "\n";
    return 0;
  }
  if (input.empty()) throw UsageError("no input given (-i <file|dir>)");
  if (algorithms.empty()) throw UsageError("no algorithm given (-a <plugin>)");
  if (vm.count("frames") && frames <= 0) throw UsageError("--frames must be >= 1 (got " + std::to_string(frames) + ")");
  if (start < 0) throw UsageError("--start must be >= 0 (got " + std::to_string(start) + ")");
  // nan and inf would pass a plain `< 0` test and silently disable the watchdog.
  if (!std::isfinite(timeout) || timeout < 0 || timeout > kMaxFrameTimeoutS)
    throw UsageError("--frame-timeout must be a number of seconds from 0 (never) to " +
                     std::to_string(static_cast<int64_t>(kMaxFrameTimeoutS)) + " (got " + format_number(timeout) + ")");

  run::RunRequest request;
  request.input = input;
  request.algorithms = algorithms;
  request.params = params;
  request.sensors = sensors;
  if (vm.count("frames")) request.frames = frames;
  request.start = start;
  request.loop.realtime = realtime;
  request.loop.preload = preload;
  request.loop.frame_timeout_s = timeout;
  request.log_frames = log_frames;
  request.progress = !log_frames && (progress || isatty(STDERR_FILENO));
  request.output_dir = vm.count("output") ? output : "slamperf-results";  // -o '' is refused
  request.overwrite = overwrite;
  request.command_line.push_back("slamperf");
  request.command_line.insert(request.command_line.end(), args.begin(), args.end());
  request.options_json = {{"frames", vm.count("frames") ? nlohmann::json(frames) : nlohmann::json(nullptr)},
                          {"start", start},
                          {"realtime", realtime},
                          {"preload", preload},
                          {"frame_timeout_s", timeout},
                          {"log_frames", log_frames}};

  return run::execute_run(request, run::create_measurements(vm));
}

}  // namespace

SLAMPERF_COMMAND("run", "benchmark algorithm plugins on a dataset (time, memory, accuracy)", run_run);
