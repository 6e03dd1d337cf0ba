// `slamperf convert rgbd-folder`: any pair of folders of colour (png/jpg/...) and 16-bit depth
// images, matched by sorted position (natural order: "2.png" before "10.png"), with given
// intrinsics and depth scale, timestamps from a rate or a file, and optional ground truth.
#pragma once

#include <filesystem>
#include <optional>

#include "runner/convert/convert_options.h"
#include "runner/trajectory/trajectory_format.h"

namespace slamperf::convert {

struct RgbdFolderInput {
  std::filesystem::path color_dir;
  std::filesystem::path depth_dir;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double depth_scale = 0;  // raw units per metre (TUM 5000, Redwood/Open3D 1000)
  // Frame i is at i / rate_hz seconds, unless timestamps_file is given: one time in seconds
  // per frame (first field of each non-comment line).
  double rate_hz = 30.0;
  std::filesystem::path timestamps_file;
  // TUM stamps must be in the frames' clock; KITTI and Redwood .log poses are per frame
  // index and take that frame's timestamp.
  std::filesystem::path groundtruth_file;
  std::optional<TrajectoryFormat> groundtruth_format;  // empty: guessed from the file
};

ConvertSummary convert_rgbd_folder(const RgbdFolderInput& input, const std::filesystem::path& out,
                                   const ConvertOptions& options);

// Image files of a folder (by extension: png, jpg, jpeg, pgm, ppm, bmp, tif, tiff), in natural
// order. Throws UserError naming the folder when it is missing or has no image.
std::vector<std::filesystem::path> list_images(const std::filesystem::path& dir, const std::string& what);

// Natural "less": digit runs compare by value ("frame2" < "frame10").
bool natural_less(const std::string& a, const std::string& b);

}  // namespace slamperf::convert
