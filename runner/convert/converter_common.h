// Helpers shared by the dataset converters: directory checks, timestamp monotonicity,
// nominal rates, ground-truth frames and the ordered image-writing loop.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "runner/convert/convert_options.h"
#include "runner/convert/image_pipeline.h"
#include "runner/dataset/container.h"
#include "runner/trajectory/trajectory.h"

namespace slamperf::convert {

// Throws UserError "<dir>: <what> directory not found" unless `dir` is a directory.
void require_directory(const std::filesystem::path& dir, const std::string& what);
// Throws UserError "<dir>: no <name> (<layout> layout)" unless `dir/name` is a file.
std::filesystem::path require_file(const std::filesystem::path& dir, const std::string& name,
                                   const std::string& layout);

dataset::WriterOptions writer_options(const ConvertOptions& options);

// `base / entry` for a file named by an index file (rgb.txt, data.csv, associations.txt).
// Throws UserError "<index>:<line>: '<entry>' ..." when the entry is absolute or has a ".."
// component: a dataset's lists name files inside the dataset, never elsewhere.
std::filesystem::path dataset_entry(const std::filesystem::path& base, const std::string& entry,
                                    const std::filesystem::path& index, size_t line);

// Refuses (UsageError) an output that is one of the files the conversion reads: `files` (index
// files, ground truth, calibration) or an image of `jobs`. Called before the writer is created.
void refuse_output_over_inputs(const std::filesystem::path& out, std::vector<std::filesystem::path> files,
                               const std::vector<ImageJob>& jobs);

// Throws UserError "file:line: timestamp ... is not after the previous one (line ...)" unless
// stamps are strictly increasing. `lines` gives the source line of each stamp.
void require_increasing(std::span<const int64_t> stamps, std::span<const size_t> lines,
                        const std::filesystem::path& file);

// (n-1) / (last - first), 0 for fewer than two stamps.
double nominal_rate_hz(std::span<const int64_t> stamps);

// Quaternion normalised, with w >= 0 (the source file's sign is not kept).
dataset::PoseSample to_pose_sample(const Eigen::Isometry3d& pose);
dataset::Matrix4 to_matrix4(const Eigen::Isometry3d& pose);

// Size of a camera's images, from decoding its first listed image (also checks the format).
ImageSize probe_image(const ImageJob& job);

// Adds the "groundtruth" sensor and one frame per pose. `stamps` may differ from the
// trajectory's own (ICL-NUIM, rgbd-folder map indices to time). Returns the frame count.
uint64_t write_ground_truth(dataset::ContainerWriter& writer, uint16_t sensor_id,
                            std::span<const int64_t> stamps, const Trajectory& trajectory);

// Decodes `jobs` in parallel and adds them to the writer in order; counts frames per sensor
// name and decoded bytes in `summary`.
void write_images(dataset::ContainerWriter& writer, const std::vector<ImageJob>& jobs,
                  const std::vector<std::string>& sensor_names, const ConvertOptions& options,
                  ConvertSummary& summary);

// Adds options.metadata plus the given pairs.
void write_metadata(dataset::ContainerWriter& writer, const ConvertOptions& options,
                    const std::vector<std::pair<std::string, std::string>>& extra);

// Removes jobs whose file is missing; returns how many were removed. Used for "listed in an
// index but not on disk", which is a warning, not an error (the EuRoC sample has four).
size_t drop_missing_files(std::vector<ImageJob>& jobs);

}  // namespace slamperf::convert
