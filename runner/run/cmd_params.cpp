// `slamperf params <algo>`: the parameters a plugin declares (type, default, range or
// choices, description), as a table or JSON.
#include <boost/program_options.hpp>
#include <cstdio>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/run/plugin_library.h"
#include "runner/run/plugin_search.h"
#include "runner/run/run_plan.h"

namespace po = boost::program_options;

namespace {

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

int run_params(slamperf::cli::Invocation& command) {
  using namespace slamperf;
  std::string algo;
  bool json = false;
  command.usage("<algo> [--json]");
  command.add_options()("json", po::bool_switch(&json), "print the declarations as JSON");
  command.positional("algo", po::value(&algo)->required(), "plugin name or path to a .so");
  if (!command.parse()) return 0;
  auto lib = run::PluginLibrary::load(run::find_plugin(algo));
  auto store = run::probe_parameters(*lib);
  if (json) {
    nlohmann::json j = {{"plugin", lib->name()}, {"path", lib->path().string()},
                        {"parameters", store.declarations_json()}};
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("%s %s: %s\n", lib->name().c_str(), lib->descriptor().version, lib->descriptor().description);
  if (store.params().empty()) std::printf("  (no parameters)\n");
  for (const auto& p : store.params()) {
    std::string constraint;
    if (!p.decl.choices.empty()) {
      for (const auto& c : p.decl.choices) constraint += (constraint.empty() ? "" : "|") + c;
    } else if (p.decl.has_range) {
      constraint = "[" + fmt(p.decl.min) + ", " + fmt(p.decl.max) + "]";
    }
    if (p.decl.vector_length) constraint += (constraint.empty() ? "" : " ") + std::string("x") + std::to_string(p.decl.vector_length);
    std::printf("  %-22s %-14s default %-14s %-18s %s\n", p.decl.name.c_str(), run::to_string(p.decl.type),
                p.decl.default_value.c_str(), constraint.c_str(), p.decl.description.c_str());
  }
  return 0;
}

}  // namespace

SLAMPERF_COMMAND("params", "show the parameters an algorithm plugin declares", run_params);
