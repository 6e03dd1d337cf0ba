// From the command line to a fully validated plan, before anything runs: the dataset is
// opened, every plugin loaded and ABI-checked, its parameters declared (a probe configure in
// the parent) and the user's -p values checked against them, its sensors matched (or those
// named by --sensors checked against its sensor sets).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runner/dataset/container.h"
#include "runner/run/algorithm_spec.h"

namespace slamperf::run {

struct AlgorithmRequest {
  std::string plugin;  // name on the plugin path, or path to a .so
  std::string alias;   // empty: the plugin's name
};

struct ParamRequest {
  std::string alias, name, value, text;  // text: the -p argument as given
};

struct SensorRequest {
  std::string alias;
  std::vector<std::string> names;  // dataset sensor names
  std::string text;                // the --sensors argument as given
};

// "-a name[=alias]"; throws UsageError.
AlgorithmRequest parse_algorithm_arg(const std::string& arg);
// "-p alias.name=value"; throws UsageError.
ParamRequest parse_param_arg(const std::string& arg);

// "--sensors alias=name[,name...]"; throws UsageError.
SensorRequest parse_sensors_arg(const std::string& arg);

// Declarations of a plugin (configure + clean in this process). Throws UserError when the
// plugin's configure fails or declares a parameter badly.
ParamStore probe_parameters(const PluginLibrary& library);

struct RunPlan {
  std::vector<AlgorithmSpec> algorithms;
};

RunPlan make_plan(const dataset::Container& container, const std::vector<std::string>& algorithm_args,
                  const std::vector<std::string>& param_args, const std::vector<std::string>& sensor_args,
                  int64_t start, std::optional<int64_t> frames);

}  // namespace slamperf::run
