// The pagmo2 runtime module (NSGA-II, hypervolume), loaded on first use so that pagmo and what
// it links never load into `slamperf run` or any other command.
#pragma once

#include <cstddef>

#include "runner/explore/pagmo/pagmo_module_abi.h"

namespace slamperf::explore {

struct PagmoModule {
  decltype(&slamperf_explore_nsga2) nsga2 = nullptr;
  decltype(&slamperf_explore_hypervolume) hypervolume = nullptr;
};

// The loaded module; throws UserError naming the file and why it cannot be loaded.
const PagmoModule& pagmo_module();

}  // namespace slamperf::explore
