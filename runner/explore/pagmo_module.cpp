#include "runner/explore/pagmo_module.h"

#include <dlfcn.h>

#include "runner/common/error.h"
#include "runner/common/printable.h"
#include "runner/common/runtime_module.h"

namespace slamperf::explore {

const PagmoModule& pagmo_module() {
  static const auto loaded = [] {
    std::pair<PagmoModule, std::string> r;
    auto m = open_runtime_module(SLAMPERF_EXPLORE_PAGMO_MODULE_FILE);
    if (!m.handle) {
      r.second = m.error;
      return r;
    }
    r.first.nsga2 = reinterpret_cast<decltype(r.first.nsga2)>(dlsym(m.handle, "slamperf_explore_nsga2"));
    r.first.hypervolume = reinterpret_cast<decltype(r.first.hypervolume)>(dlsym(m.handle, "slamperf_explore_hypervolume"));
    if (!r.first.nsga2 || !r.first.hypervolume) r.second = printable(m.file.string()) + ": not the slamperf pagmo module";
    return r;
  }();
  if (!loaded.second.empty()) throw UserError("explore needs its pagmo2 module: " + loaded.second);
  return loaded.first;
}

}  // namespace slamperf::explore
