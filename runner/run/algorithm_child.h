// The child process of one algorithm: configures and initialises the plugin, runs the frame
// loop and streams one record per processed frame to the parent. Never returns.
#pragma once

#include <filesystem>
#include <span>

#include "dataset/container.h"
#include "run/algorithm_spec.h"
#include "run/child_protocol.h"
#include "run/measurement.h"

namespace slamperf::run {

[[noreturn]] void run_algorithm_child(const AlgorithmSpec& spec, const dataset::Container& container,
                                      const LoopOptions& options,
                                      std::span<Measurement* const> measurements,
                                      const std::filesystem::path& output_dir, int fd,
                                      SharedChildStatus* status);

}  // namespace slamperf::run
