// Runs one algorithm isolated in a child process (fork; the mmapped dataset is shared
// read-only) and collects its records. A crash (signal), a hang past --frame-timeout (the
// child is killed), an early exit or a false return becomes a status in the result; the
// parent and the other algorithms carry on.
#pragma once

#include <filesystem>
#include <span>

#include "runner/dataset/container.h"
#include "runner/run/algorithm_result.h"
#include "runner/run/algorithm_spec.h"
#include "runner/run/measurement.h"
#include "runner/run/results_writer.h"

namespace slamperf::run {

AlgorithmResult run_isolated(const AlgorithmSpec& spec, const dataset::Container& container,
                             const LoopOptions& options, std::span<Measurement* const> measurements,
                             const std::filesystem::path& output_dir, ResultsWriter& writer);

}  // namespace slamperf::run
