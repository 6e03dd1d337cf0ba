#include "run/run_plan.h"

#include <cctype>
#include <set>

#include "common/error.h"
#include "run/heap_counters.h"
#include "run/plugin_host.h"
#include "run/plugin_search.h"

namespace slamperf::run {
namespace {

bool valid_alias(const std::string& a) {
  if (a.empty()) return false;
  for (char c : a)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) return false;
  return true;
}

}  // namespace

AlgorithmRequest parse_algorithm_arg(const std::string& arg) {
  AlgorithmRequest r;
  size_t eq = arg.rfind('=');
  r.plugin = eq == std::string::npos ? arg : arg.substr(0, eq);
  if (eq != std::string::npos) {
    r.alias = arg.substr(eq + 1);
    if (!valid_alias(r.alias))
      throw UsageError("-a " + arg + ": alias '" + r.alias + "' must be [A-Za-z0-9_-]+");
  }
  if (r.plugin.empty()) throw UsageError("-a " + arg + ": no plugin name");
  return r;
}

ParamRequest parse_param_arg(const std::string& arg) {
  size_t eq = arg.find('=');
  size_t dot = arg.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
    throw UsageError("-p " + arg + ": expected <alias>.<parameter>=<value>");
  return {arg.substr(0, dot), arg.substr(dot + 1, eq - dot - 1), arg.substr(eq + 1), arg};
}

ParamStore probe_parameters(const PluginLibrary& library) {
  heap::Scope runner(true);
  ParamStore store;
  std::vector<std::string> errors;
  PluginHost host(store, false, ".", [&](uint32_t level, const char* message) {
    if (level >= SLAMPERF_LOG_ERROR) errors.emplace_back(message);
  });
  const auto& d = library.descriptor();
  void* instance = d.configure(host.raw());
  if (!instance)
    throw UserError("plugin '" + library.path().string() + "': configure returned NULL" +
                    (errors.empty() ? "" : " (" + errors.front() + ")"));
  d.clean(instance);
  if (!errors.empty()) throw UserError("plugin '" + library.path().string() + "': " + errors.front());
  return store;
}

RunPlan make_plan(const dataset::Container& container, const std::vector<std::string>& algorithm_args,
                  const std::vector<std::string>& param_args, int64_t start,
                  std::optional<int64_t> frames) {
  if (algorithm_args.empty()) throw UsageError("no algorithm given (-a <plugin>)");
  RunPlan plan;
  std::set<std::string> aliases;
  for (const auto& arg : algorithm_args) {
    AlgorithmRequest req = parse_algorithm_arg(arg);
    AlgorithmSpec spec;
    spec.library = PluginLibrary::load(find_plugin(req.plugin));
    spec.alias = req.alias.empty() ? spec.library->name() : req.alias;
    if (!aliases.insert(spec.alias).second)
      throw UsageError("-a " + arg + ": alias '" + spec.alias +
                       "' is used twice (run one plugin twice with -a name=alias1 -a name=alias2)");
    spec.params = probe_parameters(*spec.library);
    spec.sensors = select_sensors(container, spec.library->sensor_sets(),
                                  "plugin '" + spec.library->name() + "' (" + spec.alias + ")");
    spec.schedule = build_schedule(container, spec.sensors.sensor_ids, spec.sensors.primary, start, frames);
    plan.algorithms.push_back(std::move(spec));
  }
  for (const auto& arg : param_args) {
    ParamRequest p = parse_param_arg(arg);
    AlgorithmSpec* target = nullptr;
    for (auto& a : plan.algorithms)
      if (a.alias == p.alias) target = &a;
    if (!target) {
      std::string known;
      for (const auto& a : plan.algorithms) known += (known.empty() ? "" : ", ") + a.alias;
      throw UsageError("-p " + arg + ": no algorithm with alias '" + p.alias + "' (given: " + known + ")");
    }
    target->params.set(p.name, p.value, "-p " + arg);
  }
  return plan;
}

}  // namespace slamperf::run
