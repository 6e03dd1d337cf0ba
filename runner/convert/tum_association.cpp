#include "runner/convert/tum_association.h"

#include <algorithm>
#include <tuple>

namespace slamperf::convert {

std::vector<std::pair<size_t, size_t>> associate_tum(std::span<const int64_t> a,
                                                    std::span<const int64_t> b,
                                                    int64_t max_diff_ns) {
  // Candidates from a sliding window instead of associate.py's all-pairs product: same set.
  struct Candidate {
    int64_t diff;
    size_t i, j;
  };
  std::vector<Candidate> candidates;
  size_t lo = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    while (lo < b.size() && b[lo] <= a[i] - max_diff_ns) ++lo;
    for (size_t j = lo; j < b.size() && b[j] < a[i] + max_diff_ns; ++j) {
      int64_t diff = a[i] > b[j] ? a[i] - b[j] : b[j] - a[i];
      if (diff < max_diff_ns) candidates.push_back({diff, i, j});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& x, const Candidate& y) {
    return std::tie(x.diff, a[x.i], b[x.j]) < std::tie(y.diff, a[y.i], b[y.j]);
  });
  std::vector<bool> used_a(a.size(), false), used_b(b.size(), false);
  std::vector<std::pair<size_t, size_t>> matches;
  for (const auto& c : candidates) {
    if (used_a[c.i] || used_b[c.j]) continue;
    used_a[c.i] = used_b[c.j] = true;
    matches.emplace_back(c.i, c.j);
  }
  std::sort(matches.begin(), matches.end());
  return matches;
}

}  // namespace slamperf::convert
