#include "runner/metrics/association.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "runner/common/error.h"

namespace slamperf::metrics {
namespace {

void require_same_stamp_kind(const Trajectory& ref, const Trajectory& est) {
  if (ref.stamp_kind != est.stamp_kind)
    throw UserError(
        "cannot associate a trajectory with frame indices (kitti/log) with one with timestamps "
        "(tum/euroc)");
}

// Equal frame indices; both index lists increase (the readers enforce it).
Association associate_by_index(const Trajectory& ref, const Trajectory& est, int64_t offset) {
  Association a;
  std::size_t i = 0, j = 0;
  while (i < ref.size() && j < est.size()) {
    const int64_t r = ref.stamps_ns[i], e = est.stamps_ns[j] + offset;
    if (r == e) {
      a.ref_index.push_back(i++);
      a.est_index.push_back(j++);
    } else if (r < e) {
      ++i;
    } else {
      ++j;
    }
  }
  return a;
}

// numpy argmin(|longer - s|): the first index of the minimum.
std::size_t nearest_linear(const std::vector<double>& longer, double s) {
  std::size_t best = 0;
  double best_diff = std::fabs(longer[0] - s);
  for (std::size_t l = 1; l < longer.size(); ++l) {
    const double d = std::fabs(longer[l] - s);
    if (d < best_diff) best_diff = d, best = l;
  }
  return best;
}

// Same result on a non-decreasing array in O(log n): float subtraction is monotone, so
// |longer - s| falls then rises; equal values are resolved to the lowest index.
std::size_t nearest_sorted(const std::vector<double>& longer, double s) {
  const auto it = std::lower_bound(longer.begin(), longer.end(), s);
  const std::size_t right = static_cast<std::size_t>(it - longer.begin());
  std::size_t best;
  double best_diff;
  if (right == longer.size()) {
    best = right - 1;
    best_diff = std::fabs(longer[best] - s);
  } else if (right == 0) {
    return 0;  // everything >= s; lower_bound is already the first of equal values
  } else {
    const double dl = std::fabs(longer[right - 1] - s), dr = std::fabs(longer[right] - s);
    if (dr < dl) return right;  // right side: diffs rise, `right` is the first of its value
    best = right - 1;
    best_diff = dl;
  }
  while (best > 0 && std::fabs(longer[best - 1] - s) == best_diff) --best;
  return best;
}

}  // namespace

Association associate_evo(const Trajectory& ref, const Trajectory& est, double max_diff,
                          double offset) {
  require_same_stamp_kind(ref, est);
  Association a;
  if (ref.empty() || est.empty()) return a;
  if (ref.stamp_kind == StampKind::FrameIndex)
    return associate_by_index(ref, est, static_cast<int64_t>(std::llround(offset)));

  const bool est_longer = est.size() > ref.size();
  std::vector<double> shorter = stamps_seconds(est_longer ? ref : est);
  std::vector<double> longer = stamps_seconds(est_longer ? est : ref);
  const double longer_offset = est_longer ? offset : -offset;  // evo: offset_2 or -offset_2
  for (double& t : longer) t += longer_offset;
  const bool sorted = std::is_sorted(longer.begin(), longer.end());
  for (std::size_t k = 0; k < shorter.size(); ++k) {
    const std::size_t l = sorted ? nearest_sorted(longer, shorter[k])
                                 : nearest_linear(longer, shorter[k]);
    if (std::fabs(longer[l] - shorter[k]) <= max_diff) {
      a.ref_index.push_back(est_longer ? k : l);
      a.est_index.push_back(est_longer ? l : k);
    }
  }
  return a;
}

Association associate_tum(const Trajectory& ref, const Trajectory& est, double max_diff,
                          double offset) {
  require_same_stamp_kind(ref, est);
  Association a;
  if (ref.empty() || est.empty()) return a;
  const std::vector<double> tr = stamps_seconds(ref);
  std::vector<double> te = stamps_seconds(est);
  // Candidates inside the window, found through the estimate stamps sorted by (t + offset).
  std::vector<std::size_t> order(te.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
  std::vector<double> shifted(te.size());
  for (std::size_t j = 0; j < te.size(); ++j) shifted[j] = te[j] + offset;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return shifted[x] < shifted[y]; });
  std::vector<double> sorted_shifted(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted_shifted[k] = shifted[order[k]];
  std::vector<std::tuple<double, double, double, std::size_t, std::size_t>> candidates;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    auto k = static_cast<std::size_t>(
        std::lower_bound(sorted_shifted.begin(), sorted_shifted.end(), tr[i] - max_diff) -
        sorted_shifted.begin());
    // Step back over values that round into the window from below.
    while (k > 0 && std::fabs(tr[i] - sorted_shifted[k - 1]) < max_diff) --k;
    for (; k < sorted_shifted.size() && sorted_shifted[k] <= tr[i] + max_diff; ++k) {
      const double diff = std::fabs(tr[i] - sorted_shifted[k]);
      if (diff < max_diff) candidates.emplace_back(diff, tr[i], te[order[k]], i, order[k]);
    }
  }
  // Python sorts (diff, a, b) tuples; equal stamps (duplicates) keep the first key as the
  // TUM scripts' dicts would have collapsed them — order by index as the final tie-break.
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> ref_used(tr.size()), est_used(te.size());
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& [diff, a_stamp, b_stamp, i, j] : candidates) {
    if (ref_used[i] || est_used[j]) continue;
    ref_used[i] = est_used[j] = true;
    pairs.emplace_back(i, j);
  }
  std::sort(pairs.begin(), pairs.end(), [&](const auto& x, const auto& y) {
    return tr[x.first] < tr[y.first] || (tr[x.first] == tr[y.first] && x.first < y.first);
  });
  for (const auto& [i, j] : pairs) {
    a.ref_index.push_back(i);
    a.est_index.push_back(j);
  }
  return a;
}

}  // namespace slamperf::metrics
