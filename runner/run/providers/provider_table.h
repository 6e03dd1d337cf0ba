// The measurement providers of `slamperf run`, in the order they start: pinning first, since
// the power sampler runs on the CPUs it leaves free.
#pragma once

#include <boost/program_options.hpp>

#include <memory>
#include <vector>

#include "runner/run/measurement.h"
#include "runner/run/providers/board_context.h"

namespace slamperf::run {

// A measurement provider: its options, and a factory that returns nullptr when the user did
// not ask for it (UsageError for options that contradict each other).
struct MeasurementProvider {
  const char* name;
  void (*add_options)(boost::program_options::options_description& options);
  std::unique_ptr<Measurement> (*create)(const boost::program_options::variables_map& vm,
                                         const std::shared_ptr<BoardContext>& board);
};

const std::vector<MeasurementProvider>& measurement_providers();

// One Measurement per provider asked for, in start order, sharing one BoardContext.
std::vector<std::unique_ptr<Measurement>> create_measurements(const boost::program_options::variables_map& vm);

}  // namespace slamperf::run
