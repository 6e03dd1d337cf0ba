// The reconstruction blocks of summary.json ("rer", "completeness"), computed after an
// algorithm finished (never in the timed window): its final point cloud (`<alias>.ply`, see
// final_cloud.h) mapped with the ATE alignment onto the dataset's ground-truth point cloud.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "runner/dataset/container.h"

namespace slamperf::run {

// When the container has a ground-truth point cloud and the algorithm left its cloud in
// `output_dir`: adds "rer" and "completeness" (metrics::add_to_json) to `block`, aligned with
// block["ate"]["alignment"]; adds "rer_error" (one line) instead when it cannot be scored (no
// alignment, an unreadable or empty cloud). Otherwise leaves `block` alone.
void add_reconstruction(const dataset::Container& container, const std::filesystem::path& output_dir,
                        const std::string& alias, nlohmann::json& block);

}  // namespace slamperf::run
