// The TUM RGB-D association rule (associate.py of the TUM benchmark tools): candidate pairs
// are those with |t_a - t_b| strictly below max_diff; they are taken greedily by increasing
// difference, each timestamp used at most once; the result is sorted by t_a.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace slamperf::convert {

// Indices (i into a, j into b). Both inputs must be sorted ascending (the converters check
// monotonicity before calling). Ties in difference are broken by (t_a, t_b) as in Python's
// tuple sort.
std::vector<std::pair<size_t, size_t>> associate_tum(std::span<const int64_t> a,
                                                    std::span<const int64_t> b,
                                                    int64_t max_diff_ns);

}  // namespace slamperf::convert
