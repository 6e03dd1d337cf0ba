// The human-readable output of `slamperf eval` (without --json).
#pragma once
#include <cstdio>
#include <string>

#include "runner/metrics/evaluate.h"

namespace slamperf::metrics {

struct EvalInputs {
  std::string ref_path, est_path, ref_format, est_format;
};

void print_eval_table(std::FILE* out, const EvalInputs& inputs, const EvalOptions& options,
                      const EvalResult& result);

}  // namespace slamperf::metrics
