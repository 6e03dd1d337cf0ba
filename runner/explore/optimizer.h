// The optimisers behind --optimizer. Each proposes decision vectors in batches and reads back
// their (minimised) objectives; it stops when the evaluator says the budget is spent. Given
// the same seed and answers, each proposes the same vectors in the same order, which is what
// lets a resumed campaign replay the recorded trials instead of running them again.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "runner/explore/search_space.h"

namespace slamperf::explore {

using Fitness = std::vector<double>;  // every objective minimised (fps negated)

// Evaluates `xs`; fills `fs` with one Fitness per vector it evaluated. Returns false when the
// budget is spent (the vectors past it are not evaluated): the optimiser then returns.
using EvaluateBatch = std::function<bool(const std::vector<std::vector<double>>& xs, std::vector<Fitness>& fs)>;

struct OptimizerSetup {
  std::vector<Dimension> dimensions;
  std::vector<double> x0;  // the defaults (trial 0), already evaluated
  Fitness f0;
  uint64_t seed = 1;
  size_t batch = 1;        // how many trials random search proposes at once
};

// Uniform sampling of the box (log-scaled dimensions uniform in the logarithm), from a
// 64-bit Mersenne Twister and the same arithmetic on every platform.
void run_random_search(const OptimizerSetup& setup, const EvaluateBatch& evaluate);

// pagmo2's NSGA-II, population 8, the defaults among the first generation; each generation is
// one batch. Throws UserError when the pagmo module is not installed.
void run_nsga2(const OptimizerSetup& setup, const EvaluateBatch& evaluate);

inline constexpr size_t kNsga2Population = 8;

// Optuna's multi-objective TPE (10 random start-up trials, multivariate), run by python3 over
// pipes (explore_tpe.py beside the runtime modules); infeasible trials are told as failed.
// Throws UserError when python3 or Optuna is missing.
void run_tpe(const OptimizerSetup& setup, const EvaluateBatch& evaluate);

// The fitness an infeasible trial is given: worse than anything a run measures.
inline constexpr double kInfeasiblePenalty = 1e30;

}  // namespace slamperf::explore
