#include "runner/convert/iclnuim_converter.h"

#include <algorithm>
#include <cmath>

#include "runner/cloud/ply_reader.h"
#include "runner/common/error.h"
#include "runner/convert/converter_common.h"
#include "runner/convert/text_table.h"
#include "runner/trajectory/trajectory_io.h"

namespace slamperf::convert {
namespace fs = std::filesystem;
namespace {

bool starts_with_dir(const std::string& path, const char* dir) {
  const std::string p = path.rfind("./", 0) == 0 ? path.substr(2) : path;
  return p.rfind(dir, 0) == 0;
}

// Index-as-seconds (exact ns of the decimal text) to a timestamp at `rate_hz`.
int64_t index_to_ns(int64_t index_as_ns, double rate_hz) {
  return static_cast<int64_t>(std::llround(static_cast<long double>(index_as_ns) / rate_hz));
}

fs::path find_ground_truth(const fs::path& dir) {
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename().string().ends_with(".gt.freiburg"))
      found.push_back(entry.path());
  std::sort(found.begin(), found.end());
  if (found.size() > 1)
    throw UserError(dir.string() + ": several *.gt.freiburg files (" + found[0].filename().string() + ", " +
                    found[1].filename().string() + "); keep one");
  return found.empty() ? fs::path{} : found[0];
}

}  // namespace

Eigen::Isometry3d iclnuim_to_positive_fy(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix4d F = Eigen::Vector4d(1, -1, 1, 1).asDiagonal();
  Eigen::Isometry3d out;
  out.matrix() = F * pose.matrix() * F;
  return out;
}

ConvertSummary convert_iclnuim(const fs::path& dir, const fs::path& out, const ConvertOptions& options) {
  require_directory(dir, "ICL-NUIM sequence");
  const fs::path assoc = require_file(dir, "associations.txt", "ICL-NUIM TUM-compatible");
  const double rate = options.iclnuim_frame_rate_hz;
  if (!(rate > 0) || !std::isfinite(rate))
    throw UsageError("--frame-rate must be positive, got " + std::to_string(rate));

  std::vector<ImageJob> jobs;
  std::vector<int64_t> rgb_stamps, depth_stamps;
  std::vector<size_t> lines;
  size_t listed = 0;
  for (const TextRow& row : read_text_table(assoc, FieldSeparator::Whitespace)) {
    require_fields(assoc, row, 4);
    // "t depth/N.png t rgb/N.png" in the release; accept either order, told apart by folder.
    int rgb_col = -1, depth_col = -1;
    for (int c : {1, 3}) {
      if (starts_with_dir(row.fields[static_cast<size_t>(c)], "rgb/")) rgb_col = c;
      if (starts_with_dir(row.fields[static_cast<size_t>(c)], "depth/")) depth_col = c;
    }
    if (rgb_col < 0 || depth_col < 0)
      throw UserError(where(assoc, row.line) + ": expected one rgb/ and one depth/ image, got '" + row.fields[1] +
                      "' and '" + row.fields[3] + "'");
    const auto rc = static_cast<size_t>(rgb_col), dc = static_cast<size_t>(depth_col);
    const int64_t t_rgb = index_to_ns(parse_seconds_to_ns(row.fields[rc - 1], assoc, row.line), rate);
    const int64_t t_depth = index_to_ns(parse_seconds_to_ns(row.fields[dc - 1], assoc, row.line), rate);
    ++listed;
    ImageJob d{1, t_depth, dataset_entry(dir, row.fields[dc], assoc, row.line), dataset::PixelFormat::DepthU16, {},
               where(assoc, row.line)};
    ImageJob c{0, t_rgb, dataset_entry(dir, row.fields[rc], assoc, row.line), dataset::PixelFormat::Rgb8, {},
               where(assoc, row.line)};
    std::error_code ec;
    if (!fs::exists(c.file, ec) || !fs::exists(d.file, ec)) continue;
    rgb_stamps.push_back(t_rgb);
    depth_stamps.push_back(t_depth);
    lines.push_back(row.line);
    jobs.push_back(std::move(c));
    jobs.push_back(std::move(d));
  }
  require_increasing(rgb_stamps, lines, assoc);
  require_increasing(depth_stamps, lines, assoc);
  if (jobs.empty()) throw UserError(assoc.string() + ": lists no existing image pair");
  ConvertSummary summary;
  summary.skipped_frames = listed - rgb_stamps.size();
  if (summary.skipped_frames > 0)
    emit_warning(options, assoc.string() + ": " + std::to_string(summary.skipped_frames) + " of " +
                              std::to_string(listed) + " listed RGB/depth pairs skipped: image missing");

  const ImageSize rgb_size = probe_image(jobs[0]);
  const ImageSize depth_size = probe_image(jobs[1]);
  if (rgb_size.width != depth_size.width || rgb_size.height != depth_size.height)
    throw UserError(jobs[1].file.string() + ": depth image is " + std::to_string(depth_size.width) + "x" +
                    std::to_string(depth_size.height) + ", colour image " + jobs[0].file.string() + " is " +
                    std::to_string(rgb_size.width) + "x" + std::to_string(rgb_size.height));
  if (rgb_size.width != 640 || rgb_size.height != 480)
    emit_warning(options, jobs[0].file.string() + ": ICL-NUIM images are 640x480, this one is " +
                              std::to_string(rgb_size.width) + "x" + std::to_string(rgb_size.height) +
                              "; the stored intrinsics are those of 640x480");
  for (auto& job : jobs) job.expected = rgb_size;

  dataset::CameraModel cam;
  cam.width = rgb_size.width;
  cam.height = rgb_size.height;
  cam.fx = kIclFx, cam.fy = -kIclFy, cam.cx = kIclCx, cam.cy = kIclCy;
  cam.distortion = dataset::Distortion::None;

  const fs::path gt_file = find_ground_truth(dir);
  refuse_output_over_inputs(out, {assoc, gt_file, options.iclnuim_ply}, jobs);
  dataset::ContainerWriter writer(out, writer_options(options));
  std::vector<std::string> names;
  dataset::SensorDesc rgb;
  rgb.type = dataset::SensorType::Rgb;
  rgb.name = "rgb";
  rgb.rate_hz = rate;
  rgb.camera = cam;
  rgb.camera.pixel_format = dataset::PixelFormat::Rgb8;
  SLAMPERF_CHECK(writer.add_sensor(rgb) == 0);
  names.push_back("rgb");
  dataset::SensorDesc depth;
  depth.type = dataset::SensorType::Depth;
  depth.name = "depth";
  depth.rate_hz = rate;
  depth.camera = cam;
  depth.camera.pixel_format = dataset::PixelFormat::DepthU16;
  depth.camera.depth_scale = 5000.0;
  SLAMPERF_CHECK(writer.add_sensor(depth) == 1);
  names.push_back("depth");

  Trajectory gt;
  std::vector<int64_t> gt_stamps;
  uint16_t gt_id = 0;
  if (!gt_file.empty()) {
    gt = read_tum(gt_file);
    for (auto& pose : gt.poses) pose = iclnuim_to_positive_fy(pose);
    for (int64_t s : gt.stamps_ns) gt_stamps.push_back(index_to_ns(s, rate));
    dataset::SensorDesc s;
    s.type = dataset::SensorType::GtTrajectory;
    s.name = "groundtruth";
    s.rate_hz = rate;
    gt_id = writer.add_sensor(s);
    names.push_back("groundtruth");
  } else {
    emit_warning(options, dir.string() + ": no *.gt.freiburg file; the container has no ground truth");
  }

  std::vector<float> cloud;
  uint16_t cloud_id = 0;
  if (!options.iclnuim_ply.empty()) {
    cloud = slamperf::cloud::read_ply_vertices(options.iclnuim_ply);
    for (size_t k = 1; k < cloud.size(); k += 3) cloud[k] = -cloud[k];  // same mirror as the poses
    dataset::SensorDesc s;
    s.type = dataset::SensorType::GtPointCloud;
    s.name = "gt-model";
    cloud_id = writer.add_sensor(s);
    names.push_back("gt-model");
  }

  std::vector<std::pair<std::string, std::string>> meta = {
      {"source-format", "iclnuim"},
      {"source-directory", fs::absolute(dir).lexically_normal().string()},
      {"iclnuim-frame-rate-hz", std::to_string(rate)},
      {"iclnuim-convention",
       "fy stored positive; ground truth and model mirrored by F=diag(1,-1,1): T' = F T F, p' = F p"}};
  if (!options.iclnuim_ply.empty()) meta.emplace_back("iclnuim-ply", fs::absolute(options.iclnuim_ply).string());
  write_metadata(writer, options, meta);

  if (!gt.empty()) summary.frames_per_sensor["groundtruth"] = write_ground_truth(writer, gt_id, gt_stamps, gt);
  if (!options.iclnuim_ply.empty()) {
    writer.add_frame(cloud_id, 0, {reinterpret_cast<const uint8_t*>(cloud.data()), cloud.size() * sizeof(float)});
    summary.frames_per_sensor["gt-model"] = 1;
  }
  write_images(writer, jobs, names, options, summary);
  writer.finish();
  return summary;
}

}  // namespace slamperf::convert
