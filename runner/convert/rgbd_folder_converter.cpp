#include "runner/convert/rgbd_folder_converter.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "runner/common/error.h"
#include "runner/convert/converter_common.h"
#include "runner/convert/text_table.h"
#include "runner/trajectory/trajectory_io.h"

namespace slamperf::convert {
namespace fs = std::filesystem;

bool natural_less(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
      std::string_view da(a.data() + i, i2 - i), db(b.data() + j, j2 - j);
      while (da.size() > 1 && da.front() == '0') da.remove_prefix(1);
      while (db.size() > 1 && db.front() == '0') db.remove_prefix(1);
      if (da.size() != db.size()) return da.size() < db.size();
      if (da != db) return da < db;
      i = i2, j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j)) return a.size() - i < b.size() - j;
  return a < b;  // equal under natural order ("01" vs "1"): fall back to plain order
}

std::vector<fs::path> list_images(const fs::path& dir, const std::string& what) {
  require_directory(dir, what);
  static const std::vector<std::string> extensions = {".png", ".jpg", ".jpeg", ".pgm", ".ppm", ".bmp", ".tif", ".tiff"};
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end(), [](const fs::path& x, const fs::path& y) {
    return natural_less(x.filename().string(), y.filename().string());
  });
  if (files.empty()) throw UserError(dir.string() + ": no images (png, jpg, pgm, ppm, bmp, tif) in the " + what + " folder");
  return files;
}

ConvertSummary convert_rgbd_folder(const RgbdFolderInput& in, const fs::path& out, const ConvertOptions& options) {
  for (double v : {in.fx, in.fy})
    if (!(v > 0) || !std::isfinite(v)) throw UsageError("--intrinsics: fx and fy must be positive");
  if (!std::isfinite(in.cx) || !std::isfinite(in.cy)) throw UsageError("--intrinsics: cx and cy must be finite");
  if (!(in.depth_scale > 0) || !std::isfinite(in.depth_scale))
    throw UsageError("--depth-scale must be positive (raw units per metre)");
  const std::vector<fs::path> colors = list_images(in.color_dir, "colour");
  const std::vector<fs::path> depths = list_images(in.depth_dir, "depth");
  if (colors.size() != depths.size())
    throw UserError(in.color_dir.string() + " has " + std::to_string(colors.size()) + " images but " +
                    in.depth_dir.string() + " has " + std::to_string(depths.size()) + "; they are paired by order");

  std::vector<int64_t> stamps;
  if (!in.timestamps_file.empty()) {
    std::vector<size_t> lines;
    for (const TextRow& row : read_text_table(in.timestamps_file, FieldSeparator::Whitespace)) {
      stamps.push_back(parse_seconds_to_ns(row.fields[0], in.timestamps_file, row.line));
      lines.push_back(row.line);
    }
    require_increasing(stamps, lines, in.timestamps_file);
    if (stamps.size() != colors.size())
      throw UserError(in.timestamps_file.string() + ": has " + std::to_string(stamps.size()) + " timestamps for " +
                      std::to_string(colors.size()) + " frames");
  } else {
    if (!(in.rate_hz > 0) || !std::isfinite(in.rate_hz)) throw UsageError("--rate must be positive");
    for (size_t i = 0; i < colors.size(); ++i)
      stamps.push_back(static_cast<int64_t>(std::llround(static_cast<long double>(i) * 1e9L / in.rate_hz)));
  }

  std::vector<ImageJob> jobs;
  jobs.reserve(2 * colors.size());
  for (size_t i = 0; i < colors.size(); ++i) {
    jobs.push_back({0, stamps[i], colors[i], dataset::PixelFormat::Rgb8, {}, ""});
    jobs.push_back({1, stamps[i], depths[i], dataset::PixelFormat::DepthU16, {}, ""});
  }
  const ImageSize size = probe_image(jobs[0]);
  const ImageSize depth_size = probe_image(jobs[1]);
  if (size.width != depth_size.width || size.height != depth_size.height)
    throw UserError(depths[0].string() + ": depth image is " + std::to_string(depth_size.width) + "x" +
                    std::to_string(depth_size.height) + ", colour image " + colors[0].string() + " is " +
                    std::to_string(size.width) + "x" + std::to_string(size.height));
  for (auto& job : jobs) job.expected = size;

  // Ground truth, with stamps in the frames' clock.
  Trajectory gt;
  std::vector<int64_t> gt_stamps;
  if (!in.groundtruth_file.empty()) {
    gt = in.groundtruth_format ? read_trajectory(in.groundtruth_file, *in.groundtruth_format)
                               : read_trajectory(in.groundtruth_file);
    if (gt.stamp_kind == StampKind::FrameIndex) {
      for (int64_t index : gt.stamps_ns) {
        if (index < 0 || static_cast<size_t>(index) >= stamps.size())
          throw UserError(in.groundtruth_file.string() + ": pose for frame " + std::to_string(index) +
                          " but the folders have " + std::to_string(stamps.size()) + " frames");
        gt_stamps.push_back(stamps[static_cast<size_t>(index)]);
      }
    } else {
      gt_stamps = gt.stamps_ns;
    }
  }

  dataset::CameraModel cam;
  cam.width = size.width;
  cam.height = size.height;
  cam.fx = in.fx, cam.fy = in.fy, cam.cx = in.cx, cam.cy = in.cy;
  const double rate = nominal_rate_hz(stamps);

  refuse_output_over_inputs(out, {in.timestamps_file, in.groundtruth_file}, jobs);
  dataset::ContainerWriter writer(out, writer_options(options));
  std::vector<std::string> names = {"rgb", "depth"};
  dataset::SensorDesc rgb;
  rgb.type = dataset::SensorType::Rgb;
  rgb.name = "rgb";
  rgb.rate_hz = rate;
  rgb.camera = cam;
  rgb.camera.pixel_format = dataset::PixelFormat::Rgb8;
  SLAMPERF_CHECK(writer.add_sensor(rgb) == 0);
  dataset::SensorDesc depth = rgb;
  depth.type = dataset::SensorType::Depth;
  depth.name = "depth";
  depth.camera.pixel_format = dataset::PixelFormat::DepthU16;
  depth.camera.depth_scale = in.depth_scale;
  SLAMPERF_CHECK(writer.add_sensor(depth) == 1);
  uint16_t gt_id = 0;
  if (!gt.empty()) {
    dataset::SensorDesc s;
    s.type = dataset::SensorType::GtTrajectory;
    s.name = "groundtruth";
    s.rate_hz = nominal_rate_hz(gt_stamps);
    gt_id = writer.add_sensor(s);
    names.push_back("groundtruth");
  }
  std::vector<std::pair<std::string, std::string>> meta = {
      {"source-format", "rgbd-folder"},
      {"color-directory", fs::absolute(in.color_dir).lexically_normal().string()},
      {"depth-directory", fs::absolute(in.depth_dir).lexically_normal().string()}};
  if (!in.groundtruth_file.empty())
    meta.emplace_back("groundtruth-file", fs::absolute(in.groundtruth_file).lexically_normal().string());
  write_metadata(writer, options, meta);

  ConvertSummary summary;
  if (!gt.empty()) summary.frames_per_sensor["groundtruth"] = write_ground_truth(writer, gt_id, gt_stamps, gt);
  write_images(writer, jobs, names, options, summary);
  writer.finish();
  return summary;
}

}  // namespace slamperf::convert
