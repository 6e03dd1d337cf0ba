// One algorithm of a run, fully resolved before anything runs: plugin, validated parameters,
// chosen sensors and the frames it will see.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "runner/run/frame_schedule.h"
#include "runner/run/param_store.h"
#include "runner/run/plugin_library.h"
#include "runner/run/sensor_selection.h"

namespace slamperf::run {

struct AlgorithmSpec {
  std::string alias;
  std::shared_ptr<PluginLibrary> library;
  ParamStore params;
  SensorSelection sensors;
  FrameSchedule schedule;
  // Why it does not run: with several -a, an algorithm the dataset has no sensor set for is
  // recorded as "skipped" while the others run. Empty when it runs.
  std::string skipped;
};

struct LoopOptions {
  bool realtime = false;
  bool preload = false;
  double frame_timeout_s = 60;
};

}  // namespace slamperf::run
