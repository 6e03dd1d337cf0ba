// `slamperf run`: benchmark one or several algorithm plugins on a dataset.
#include <unistd.h>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/run/providers/provider_table.h"
#include "runner/run/run_options.h"
#include "runner/run/run_session.h"

namespace {

int run_run(slamperf::cli::Invocation& command) {
  using namespace slamperf;
  run::RunOptions o;
  command.usage(run::kRunUsage);
  run::declare_run_options(command.options(), o);
  if (!command.parse()) return 0;
  const auto& vm = command.vm();
  const auto& args = command.args();
  run::check_run_options(o, vm);
  const auto& [input, output, algorithms, params, sensors, frames, start, timeout, realtime, preload, log_frames,
               progress, overwrite] = o;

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
  request.command_line.insert(request.command_line.end(), args.begin(), args.end());  // args[0]: "run"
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
