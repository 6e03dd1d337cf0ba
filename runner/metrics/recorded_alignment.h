// The trajectory alignment a `slamperf run` recorded for one algorithm: summary.json's
// algorithms[].ate.alignment (type, scale, 4x4 matrix mapping the estimate's frame onto the
// ground truth's), for aligning that algorithm's point cloud afterwards.
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <string>

namespace slamperf::metrics {

struct RecordedAlignment {
  std::string alias;
  std::string type;  // "se3", "sim3", ...
  double scale = 1;
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
};

// `run` is a result directory (or its summary.json). The algorithm is `alias`; when empty, the
// one whose alias is the stem of `cloud_file` (its `<alias>.ply`), else the only one. Throws
// UserError naming the file on a missing or malformed summary, an unknown or ambiguous
// algorithm, or one without an alignment (no ground truth, or accuracy_error).
RecordedAlignment read_recorded_alignment(const std::filesystem::path& run, const std::string& alias,
                                          const std::filesystem::path& cloud_file);

}  // namespace slamperf::metrics
