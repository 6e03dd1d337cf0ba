// Nearest-neighbour distances from one point cloud to another (a k-d tree: nanoflann) and
// their summary: mean, median, RMSE and the share of points within 1, 2 and 5 cm.
#pragma once
#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace slamperf::metrics {

// A k-d tree over a cloud of x y z triplets. The cloud's storage must outlive the index.
class NearestNeighbourIndex {
 public:
  explicit NearestNeighbourIndex(std::span<const float> xyz);
  ~NearestNeighbourIndex();
  NearestNeighbourIndex(const NearestNeighbourIndex&) = delete;
  NearestNeighbourIndex& operator=(const NearestNeighbourIndex&) = delete;

  std::size_t size() const;
  // Squared distance from p[0..2] to the nearest indexed point; the index must not be empty.
  // Safe to call from several threads at once.
  float nearest_squared_distance(const float* p) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

// Distance from each point of `queries` (x y z triplets) to its nearest neighbour in `index`,
// in query order. Split over up to `threads` threads (0: the hardware's); the values do not
// depend on the split.
std::vector<double> nearest_distances(std::span<const float> queries, const NearestNeighbourIndex& index,
                                      unsigned threads = 0);

struct CloudDistanceStats {
  std::size_t n = 0;  // distances summarised
  double mean = 0, median = 0, rmse = 0;               // metres
  double within_1cm = 0, within_2cm = 0, within_5cm = 0;  // share of distances <= 1/2/5 cm, 0..1
};

// Throws std::invalid_argument on an empty array. Median as numpy's (mean of the middle two).
CloudDistanceStats summarize_distances(std::span<const double> distances);

// {"mean","median","rmse","within_1cm","within_2cm","within_5cm","n"}
nlohmann::json to_json(const CloudDistanceStats& stats);

}  // namespace slamperf::metrics
