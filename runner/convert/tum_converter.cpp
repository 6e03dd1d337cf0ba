#include "runner/convert/tum_converter.h"

#include <cmath>
#include <limits>

#include "runner/common/error.h"
#include "runner/convert/converter_common.h"
#include "runner/convert/freiburg_camera.h"
#include "runner/convert/text_table.h"
#include "runner/convert/tum_association.h"
#include "runner/trajectory/trajectory_io.h"

namespace slamperf::convert {
namespace fs = std::filesystem;
namespace {

struct ImageList {
  std::vector<int64_t> stamps;
  std::vector<size_t> lines;
  std::vector<fs::path> files;
};

ImageList read_image_list(const fs::path& dir, const fs::path& file) {
  ImageList list;
  for (const TextRow& row : read_text_table(file, FieldSeparator::Whitespace)) {
    require_fields(file, row, 2);
    list.stamps.push_back(parse_seconds_to_ns(row.fields[0], file, row.line));
    list.lines.push_back(row.line);
    list.files.push_back(dataset_entry(dir, row.fields[1], file, row.line));
  }
  require_increasing(list.stamps, list.lines, file);
  return list;
}

dataset::CameraModel camera_model(const FreiburgCamera& cam, ImageSize size, dataset::PixelFormat format) {
  dataset::CameraModel m;
  m.width = size.width;
  m.height = size.height;
  m.pixel_format = format;
  m.fx = cam.fx, m.fy = cam.fy, m.cx = cam.cx, m.cy = cam.cy;
  m.distortion = cam.distortion;
  m.distortion_coeffs = cam.coeffs;
  return m;
}

}  // namespace

ConvertSummary convert_tum(const fs::path& dir, const fs::path& out, const ConvertOptions& options) {
  // Options first: a usage error is reported as such whatever the directory holds.
  if (!(options.tum_max_diff_s > 0) || options.tum_max_diff_s > 10)
    throw UsageError("--max-diff must be in (0, 10] seconds, got " + std::to_string(options.tum_max_diff_s));
  if (!options.tum_camera.empty()) freiburg_camera(options.tum_camera);
  require_directory(dir, "TUM sequence");
  const fs::path rgb_txt = require_file(dir, "rgb.txt", "TUM RGB-D");
  const fs::path depth_txt = require_file(dir, "depth.txt", "TUM RGB-D");

  std::string camera_name = options.tum_camera.empty() ? freiburg_camera_from_path(dir) : options.tum_camera;
  if (camera_name.empty())
    throw UsageError(dir.string() + ": cannot tell the Freiburg camera from the directory name; "
                     "pass --camera fr1|fr2|fr3|ros");
  const FreiburgCamera camera = freiburg_camera(camera_name);

  const ImageList rgb = read_image_list(dir, rgb_txt);
  const ImageList depth = read_image_list(dir, depth_txt);
  const auto max_diff_ns = static_cast<int64_t>(std::llround(options.tum_max_diff_s * 1e9));
  const auto pairs = associate_tum(rgb.stamps, depth.stamps, max_diff_ns);
  if (pairs.empty())
    throw UserError(dir.string() + ": no RGB/depth pair closer than " + std::to_string(options.tum_max_diff_s) +
                    " s between rgb.txt and depth.txt");

  // Jobs in time order; a pair with a missing file is dropped as a whole.
  std::vector<ImageJob> jobs;
  jobs.reserve(2 * pairs.size());
  size_t missing_pairs = 0;
  for (const auto& [i, j] : pairs) {
    ImageJob c{0, rgb.stamps[i], rgb.files[i], dataset::PixelFormat::Rgb8, {}, where(rgb_txt, rgb.lines[i])};
    ImageJob d{1, depth.stamps[j], depth.files[j], dataset::PixelFormat::DepthU16, {}, where(depth_txt, depth.lines[j])};
    std::error_code ec;
    if (!fs::exists(c.file, ec) || !fs::exists(d.file, ec)) {
      ++missing_pairs;
      continue;
    }
    if (d.timestamp_ns < c.timestamp_ns)
      jobs.push_back(std::move(d)), jobs.push_back(std::move(c));
    else
      jobs.push_back(std::move(c)), jobs.push_back(std::move(d));
  }
  if (jobs.empty()) throw UserError(dir.string() + ": none of the associated images exist");
  ConvertSummary summary;
  if (missing_pairs > 0) {
    summary.skipped_frames = missing_pairs;
    emit_warning(options, dir.string() + ": " + std::to_string(missing_pairs) + " of " +
                              std::to_string(pairs.size()) +
                              " RGB/depth pairs skipped: a listed image is missing");
  }

  const ImageJob& first_rgb = jobs[0].sensor_id == 0 ? jobs[0] : jobs[1];
  const ImageJob& first_depth = jobs[0].sensor_id == 1 ? jobs[0] : jobs[1];
  const ImageSize rgb_size = probe_image(first_rgb);
  const ImageSize depth_size = probe_image(first_depth);
  if (rgb_size.width != depth_size.width || rgb_size.height != depth_size.height)
    throw UserError(first_depth.file.string() + ": depth image is " + std::to_string(depth_size.width) + "x" +
                    std::to_string(depth_size.height) + " but the colour image " + first_rgb.file.string() +
                    " is " + std::to_string(rgb_size.width) + "x" + std::to_string(rgb_size.height));
  for (auto& job : jobs) job.expected = rgb_size;

  std::vector<int64_t> rgb_stamps, depth_stamps;
  for (const auto& job : jobs) (job.sensor_id == 0 ? rgb_stamps : depth_stamps).push_back(job.timestamp_ns);

  refuse_output_over_inputs(out, {rgb_txt, depth_txt, dir / "groundtruth.txt", dir / "accelerometer.txt"}, jobs);
  dataset::ContainerWriter writer(out, writer_options(options));
  std::vector<std::string> names;
  dataset::SensorDesc rgb_sensor;
  rgb_sensor.type = dataset::SensorType::Rgb;
  rgb_sensor.name = "rgb";
  rgb_sensor.rate_hz = nominal_rate_hz(rgb_stamps);
  rgb_sensor.camera = camera_model(camera, rgb_size, dataset::PixelFormat::Rgb8);
  SLAMPERF_CHECK(writer.add_sensor(rgb_sensor) == 0);
  names.push_back("rgb");

  dataset::SensorDesc depth_sensor;
  depth_sensor.type = dataset::SensorType::Depth;
  depth_sensor.name = "depth";
  depth_sensor.rate_hz = nominal_rate_hz(depth_stamps);
  depth_sensor.camera = camera_model(camera, depth_size, dataset::PixelFormat::DepthU16);
  depth_sensor.camera.depth_scale = 5000.0;
  SLAMPERF_CHECK(writer.add_sensor(depth_sensor) == 1);
  names.push_back("depth");

  // Ground truth (optional: TUM's validation sequences have none).
  Trajectory gt;
  const fs::path gt_file = dir / "groundtruth.txt";
  uint16_t gt_id = 0;
  std::error_code ec;
  if (fs::is_regular_file(gt_file, ec)) {
    gt = read_tum(gt_file);
    dataset::SensorDesc s;
    s.type = dataset::SensorType::GtTrajectory;
    s.name = "groundtruth";
    s.rate_hz = nominal_rate_hz(gt.stamps_ns);
    gt_id = writer.add_sensor(s);
    names.push_back("groundtruth");
  }

  // Accelerometer (optional).
  std::vector<int64_t> accel_stamps;
  std::vector<size_t> accel_lines;
  std::vector<dataset::AccelSample> accel;
  const fs::path accel_file = dir / "accelerometer.txt";
  uint16_t accel_id = 0;
  if (fs::is_regular_file(accel_file, ec)) {
    for (const TextRow& row : read_text_table(accel_file, FieldSeparator::Whitespace)) {
      require_fields(accel_file, row, 4);
      accel_stamps.push_back(parse_seconds_to_ns(row.fields[0], accel_file, row.line));
      accel_lines.push_back(row.line);
      dataset::AccelSample sample{};
      for (int k = 0; k < 3; ++k)
        sample.accel[k] = parse_double(row.fields[static_cast<size_t>(k + 1)], accel_file, row.line);
      accel.push_back(sample);
    }
    require_increasing(accel_stamps, accel_lines, accel_file);
    dataset::SensorDesc s;
    s.type = dataset::SensorType::Accelerometer;  // the Kinect has no gyroscope
    s.name = "accelerometer";
    s.rate_hz = nominal_rate_hz(accel_stamps);
    accel_id = writer.add_sensor(s);
    names.push_back("accelerometer");
  }

  std::vector<std::pair<std::string, std::string>> meta = {
      {"source-format", "tum"},
      {"source-directory", fs::absolute(dir).lexically_normal().string()},
      {"tum-camera", camera.name},
      {"tum-max-diff-s", std::to_string(options.tum_max_diff_s)}};
  if (!accel.empty())
    meta.emplace_back("accelerometer", "Kinect accelerometer (no gyroscope), noise parameters unknown (0)");
  write_metadata(writer, options, meta);

  if (!gt.empty()) summary.frames_per_sensor["groundtruth"] = write_ground_truth(writer, gt_id, gt.stamps_ns, gt);
  for (size_t k = 0; k < accel.size(); ++k)
    writer.add_frame(accel_id, accel_stamps[k], {reinterpret_cast<const uint8_t*>(&accel[k]), sizeof(accel[k])});
  if (!accel.empty()) summary.frames_per_sensor["accelerometer"] = accel.size();

  write_images(writer, jobs, names, options, summary);
  writer.finish();
  return summary;
}

}  // namespace slamperf::convert
