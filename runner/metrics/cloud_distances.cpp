#include "runner/metrics/cloud_distances.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <thread>

#include "runner/metrics/statistics.h"

namespace slamperf::metrics {
namespace {

// nanoflann's dataset interface over x y z triplets.
struct TripletCloud {
  std::span<const float> xyz;
  std::size_t kdtree_get_point_count() const { return xyz.size() / 3; }
  float kdtree_get_pt(std::size_t index, std::size_t dim) const { return xyz[3 * index + dim]; }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox&) const {
    return false;  // nanoflann computes it
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, TripletCloud>,
                                                   TripletCloud, 3, uint32_t>;

// Leaves of a few points: fewer distance evaluations per query than nanoflann's default of 10
// for 1-nearest-neighbour queries, at a slightly larger tree.
constexpr std::size_t kLeafSize = 8;
// Below this many queries a second thread costs more than it saves.
constexpr std::size_t kQueriesPerThread = 20000;

}  // namespace

struct NearestNeighbourIndex::Tree {
  explicit Tree(std::span<const float> xyz)
      : cloud{xyz}, index(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize)) {}
  TripletCloud cloud;  // referenced by `index`: declared first
  KdTree index;
};

NearestNeighbourIndex::NearestNeighbourIndex(std::span<const float> xyz) : tree_(std::make_unique<Tree>(xyz)) {}
NearestNeighbourIndex::~NearestNeighbourIndex() = default;

std::size_t NearestNeighbourIndex::size() const { return tree_->cloud.kdtree_get_point_count(); }

float NearestNeighbourIndex::nearest_squared_distance(const float* p) const {
  uint32_t nearest = 0;
  float squared = 0;
  nanoflann::KNNResultSet<float, uint32_t> result(1);
  result.init(&nearest, &squared);
  tree_->index.findNeighbors(result, p, nanoflann::SearchParams());
  return squared;
}

std::vector<double> nearest_distances(std::span<const float> queries, const NearestNeighbourIndex& index,
                                      unsigned threads) {
  const std::size_t n = queries.size() / 3;
  std::vector<double> distances(n);
  auto work = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      distances[i] = std::sqrt(static_cast<double>(index.nearest_squared_distance(&queries[3 * i])));
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t parts = std::clamp<std::size_t>(n / kQueriesPerThread, 1, threads);
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < parts; ++k) pool.emplace_back(work, n * k / parts, n * (k + 1) / parts);
  work(0, n / parts);
  for (auto& t : pool) t.join();
  return distances;
}

CloudDistanceStats summarize_distances(std::span<const double> distances) {
  const Statistics s = compute_statistics(distances);
  CloudDistanceStats c;
  c.n = s.n;
  c.mean = s.mean;
  c.median = s.median;
  c.rmse = s.rmse;
  std::size_t within[3] = {0, 0, 0};
  for (double d : distances) {
    within[0] += d <= 0.01;
    within[1] += d <= 0.02;
    within[2] += d <= 0.05;
  }
  const double total = static_cast<double>(s.n);
  c.within_1cm = static_cast<double>(within[0]) / total;
  c.within_2cm = static_cast<double>(within[1]) / total;
  c.within_5cm = static_cast<double>(within[2]) / total;
  return c;
}

nlohmann::json to_json(const CloudDistanceStats& stats) {
  return {{"mean", stats.mean},           {"median", stats.median},         {"rmse", stats.rmse},
          {"within_1cm", stats.within_1cm}, {"within_2cm", stats.within_2cm}, {"within_5cm", stats.within_5cm},
          {"n", stats.n}};
}

}  // namespace slamperf::metrics
