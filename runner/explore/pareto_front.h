// The non-dominated feasible trials of a campaign and their hypervolume, written as
// DIR/front.json. Objectives are oriented for minimisation (fps negated) and normalised by the
// feasible trials' ideal (best) and nadir (worst) value each, so that every objective spans
// [0, 1]; the hypervolume is measured up to the reference point 1.1 in every normalised
// objective (10 % beyond the worst feasible value), so every feasible trial contributes.
#pragma once

#include <filesystem>
#include <vector>

#include "runner/explore/objectives.h"
#include "runner/explore/trials_table.h"

namespace slamperf::explore {

inline constexpr double kReferenceMargin = 1.1;

// Indices of the points (minimised) that no other point dominates; equal points are all kept.
std::vector<size_t> non_dominated(const std::vector<std::vector<double>>& points);

// Minimised form of one feasible row's objective values.
std::vector<double> oriented(const TrialRow& row, const std::vector<Objective>& objectives);

struct Normalisation {
  std::vector<double> ideal, nadir;  // minimised units, per objective
};
Normalisation normalisation_of(const std::vector<std::vector<double>>& points);

// Hypervolume of `points` (minimised) normalised by `n`, up to kReferenceMargin (pagmo2).
double hypervolume(const std::vector<std::vector<double>>& points, const Normalisation& n);

// Writes DIR/front.json (atomically) from the rows of trials.csv.
void write_front(const std::filesystem::path& dir, const TrialsTable& table, const std::vector<Objective>& objectives,
                 const std::vector<std::string>& param_names);

}  // namespace slamperf::explore
