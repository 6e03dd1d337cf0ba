// The child process of one algorithm: configures and initialises the plugin, runs the frame
// loop and streams one record per processed frame to the parent. Never returns.
#pragma once

#include <filesystem>
#include <span>

#include "runner/dataset/container.h"
#include "runner/run/algorithm_spec.h"
#include "runner/run/child_protocol.h"
#include "runner/run/measurement.h"

namespace slamperf::run {

[[noreturn]] void run_algorithm_child(const AlgorithmSpec& spec, const dataset::Container& container,
                                      const LoopOptions& options,
                                      std::span<Measurement* const> measurements,
                                      const std::filesystem::path& output_dir, int fd,
                                      SharedChildStatus* status);

}  // namespace slamperf::run
