#include "runner/run/run_plan.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "runner/common/error.h"
#include "runner/run/heap_counters.h"
#include "runner/run/plugin_host.h"
#include "runner/run/plugin_search.h"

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

SensorRequest parse_sensors_arg(const std::string& arg) {
  size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
    throw UsageError("--sensors " + arg + ": expected <alias>=<sensor>[,<sensor>...] (sensor names as slamperf info lists them)");
  SensorRequest r{arg.substr(0, eq), {}, arg};
  for (size_t begin = eq + 1;;) {
    size_t comma = arg.find(',', begin);
    std::string name = arg.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (name.empty()) throw UsageError("--sensors " + arg + ": empty sensor name");
    r.names.push_back(name);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return r;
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
                  const std::vector<std::string>& param_args, const std::vector<std::string>& sensor_args,
                  int64_t start, std::optional<int64_t> frames) {
  if (algorithm_args.empty()) throw UsageError("no algorithm given (-a <plugin>)");
  RunPlan plan;
  std::map<std::string, SensorRequest> sensor_requests;
  for (const auto& arg : sensor_args) {
    SensorRequest req = parse_sensors_arg(arg);
    auto [it, added] = sensor_requests.emplace(req.alias, req);
    if (!added)
      throw UsageError("--sensors " + arg + ": alias '" + req.alias + "' already has --sensors " + it->second.text);
  }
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
    plan.algorithms.push_back(std::move(spec));
  }
  auto known_aliases = [&] {
    std::string known;
    for (const auto& a : plan.algorithms) known += (known.empty() ? "" : ", ") + a.alias;
    return known;
  };
  for (const auto& [alias, req] : sensor_requests)
    if (!aliases.count(alias))
      throw UsageError("--sensors " + req.text + ": no algorithm with alias '" + alias + "' (given: " +
                       known_aliases() + ")");
  std::string skipped;
  for (auto& spec : plan.algorithms) {
    const std::string label = "plugin '" + spec.library->name() + "' (" + spec.alias + ")";
    auto req = sensor_requests.find(spec.alias);
    if (req != sensor_requests.end()) {
      spec.sensors = select_named_sensors(container, spec.library->sensor_sets(), req->second.names,
                                          "--sensors " + req->second.text, label);
    } else {
      try {
        spec.sensors = select_sensors(container, spec.library->sensor_sets(), label);
      } catch (const UserError& e) {
        // One algorithm the dataset cannot serve does not stop the others.
        if (plan.algorithms.size() == 1) throw;
        spec.skipped = e.what();
        skipped += (skipped.empty() ? "" : "; ") + spec.skipped;
        continue;
      }
    }
    spec.schedule = build_schedule(container, spec.sensors.sensor_ids, spec.sensors.primary, start, frames);
  }
  if (std::all_of(plan.algorithms.begin(), plan.algorithms.end(), [](const auto& a) { return !a.skipped.empty(); }))
    throw UserError("no algorithm can run on this dataset: " + skipped);
  for (const auto& arg : param_args) {
    ParamRequest p = parse_param_arg(arg);
    AlgorithmSpec* target = nullptr;
    for (auto& a : plan.algorithms)
      if (a.alias == p.alias) target = &a;
    if (!target)
      throw UsageError("-p " + arg + ": no algorithm with alias '" + p.alias + "' (given: " + known_aliases() + ")");
    target->params.set(p.name, p.value, "-p " + arg);
  }
  return plan;
}

}  // namespace slamperf::run
