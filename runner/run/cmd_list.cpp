// `slamperf list`: the plugins found on the plugin path, with their sensor sets.
#include <cstdio>
#include <exception>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/run/plugin_library.h"
#include "runner/run/plugin_search.h"

namespace {

int run_list(slamperf::cli::Invocation& command) {
  using namespace slamperf;
  command.usage("");
  command.about("Lists the plugins on the plugin path.");
  if (!command.parse()) return 0;
  std::printf("plugin path:");
  for (const auto& d : run::plugin_search_path()) std::printf(" %s", d.c_str());
  std::printf("\n");
  auto files = run::all_plugin_files();
  if (files.empty()) std::printf("no plugins found\n");
  for (const auto& f : files) {
    try {
      auto lib = run::PluginLibrary::load(f);
      const auto& d = lib->descriptor();
      std::string sets;
      for (uint32_t s : lib->sensor_sets()) sets += (sets.empty() ? "" : " | ") + run::sensor_set_to_string(s);
      std::printf("%-20s %-8s sensors: %-28s %s\n", d.name, d.version ? d.version : "", sets.c_str(),
                  d.description ? d.description : "");
      std::printf("%-20s %s\n", "", f.c_str());
    } catch (const std::exception& e) {
      std::printf("%-20s not loadable: %s\n", f.filename().c_str(), e.what());
    }
  }
  return 0;
}

}  // namespace

SLAMPERF_COMMAND("list", "list the algorithm plugins found, with their sensor sets", run_list);
