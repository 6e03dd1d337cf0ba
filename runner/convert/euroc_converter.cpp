#include "runner/convert/euroc_converter.h"

#include <algorithm>

#include "runner/common/error.h"
#include "runner/convert/converter_common.h"
#include "runner/convert/euroc_sensor_yaml.h"
#include "runner/convert/text_table.h"
#include "runner/trajectory/trajectory_io.h"

namespace slamperf::convert {
namespace fs = std::filesystem;
namespace {

fs::path find_mav0(const fs::path& dir) {
  require_directory(dir, "EuRoC");
  std::error_code ec;
  if (fs::is_regular_file(dir / "cam0" / "data.csv", ec) || fs::is_regular_file(dir / "imu0" / "data.csv", ec))
    return dir;
  if (fs::is_directory(dir / "mav0", ec)) return dir / "mav0";
  throw UserError(dir.string() + ": not an EuRoC mav0 directory (no cam0/data.csv, imu0/data.csv or mav0/)");
}

// cam0, cam1, ... in numeric order.
std::vector<std::string> camera_dirs(const fs::path& mav0) {
  std::vector<std::pair<int, std::string>> found;
  for (const auto& entry : fs::directory_iterator(mav0)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.size() < 4 || name.rfind("cam", 0) != 0) continue;
    if (!std::all_of(name.begin() + 3, name.end(), [](char c) { return c >= '0' && c <= '9'; })) continue;
    std::error_code ec;
    if (fs::is_regular_file(entry.path() / "data.csv", ec)) found.emplace_back(std::stoi(name.substr(3)), name);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> names;
  for (auto& [n, name] : found) names.push_back(name);
  return names;
}

}  // namespace

ConvertSummary convert_euroc(const fs::path& dir, const fs::path& out, const ConvertOptions& options) {
  const fs::path mav0 = find_mav0(dir);
  ConvertSummary summary;
  std::vector<std::string> names;
  std::vector<ImageJob> jobs;
  std::vector<dataset::SensorDesc> cameras;
  std::vector<fs::path> read_files;  // besides the images: for refuse_output_over_inputs

  for (const std::string& cam : camera_dirs(mav0)) {
    const fs::path csv = mav0 / cam / "data.csv";
    read_files.insert(read_files.end(), {csv, mav0 / cam / "sensor.yaml"});
    const EurocSensorYaml yaml = read_euroc_sensor_yaml(require_file(mav0 / cam, "sensor.yaml", "EuRoC camera"),
                                                        EurocSensorKind::Camera);
    std::vector<ImageJob> cam_jobs;
    std::vector<int64_t> stamps;
    std::vector<size_t> lines;
    const auto id = static_cast<uint16_t>(cameras.size());
    for (const TextRow& row : read_text_table(csv, FieldSeparator::Comma)) {
      require_fields(csv, row, 2);
      stamps.push_back(parse_ns(row.fields[0], csv, row.line));
      lines.push_back(row.line);
      cam_jobs.push_back({id, stamps.back(), dataset_entry(mav0 / cam / "data", row.fields[1], csv, row.line), dataset::PixelFormat::Grey8,
                          {yaml.width, yaml.height}, where(csv, row.line)});
    }
    require_increasing(stamps, lines, csv);
    const size_t listed = cam_jobs.size();
    const size_t missing = drop_missing_files(cam_jobs);
    if (missing > 0) {
      summary.skipped_frames += missing;
      emit_warning(options, csv.string() + ": " + std::to_string(missing) + " of " + std::to_string(listed) +
                                " listed images are missing in " + (mav0 / cam / "data").string() + "; skipped");
    }
    if (cam_jobs.empty()) throw UserError(csv.string() + ": lists no existing image");
    // The image itself must agree with sensor.yaml's resolution.
    const ImageSize size = probe_image(ImageJob{cam_jobs[0].sensor_id, 0, cam_jobs[0].file, dataset::PixelFormat::Grey8,
                                                {}, cam_jobs[0].origin});
    if (size.width != yaml.width || size.height != yaml.height)
      throw UserError(cam_jobs[0].file.string() + ": image is " + std::to_string(size.width) + "x" +
                      std::to_string(size.height) + " but " + (mav0 / cam / "sensor.yaml").string() +
                      " says resolution " + std::to_string(yaml.width) + "x" + std::to_string(yaml.height));
    dataset::SensorDesc s;
    s.type = dataset::SensorType::Grey;
    s.name = cam;
    s.rate_hz = yaml.rate_hz;
    s.T_body_sensor = yaml.T_BS;
    s.camera.width = yaml.width;
    s.camera.height = yaml.height;
    s.camera.pixel_format = dataset::PixelFormat::Grey8;
    s.camera.fx = yaml.fx, s.camera.fy = yaml.fy, s.camera.cx = yaml.cx, s.camera.cy = yaml.cy;
    s.camera.distortion = yaml.distortion;
    s.camera.distortion_coeffs = yaml.distortion_coeffs;
    cameras.push_back(s);
    jobs.insert(jobs.end(), cam_jobs.begin(), cam_jobs.end());
  }
  // Interleave the cameras in time order (stable: cam0 before cam1 at equal stamps).
  std::stable_sort(jobs.begin(), jobs.end(),
                   [](const ImageJob& a, const ImageJob& b) { return a.timestamp_ns < b.timestamp_ns; });

  // IMU.
  std::vector<int64_t> imu_stamps;
  std::vector<dataset::ImuSample> imu;
  dataset::SensorDesc imu_sensor;
  const fs::path imu_csv = mav0 / "imu0" / "data.csv";
  std::error_code ec;
  const bool has_imu = fs::is_regular_file(imu_csv, ec);
  if (has_imu) {
    const EurocSensorYaml yaml =
        read_euroc_sensor_yaml(require_file(mav0 / "imu0", "sensor.yaml", "EuRoC IMU"), EurocSensorKind::Imu);
    std::vector<size_t> lines;
    for (const TextRow& row : read_text_table(imu_csv, FieldSeparator::Comma)) {
      require_fields(imu_csv, row, 7);
      imu_stamps.push_back(parse_ns(row.fields[0], imu_csv, row.line));
      lines.push_back(row.line);
      dataset::ImuSample sample{};
      for (size_t k = 0; k < 3; ++k) {
        sample.gyro[k] = parse_double(row.fields[1 + k], imu_csv, row.line);
        sample.accel[k] = parse_double(row.fields[4 + k], imu_csv, row.line);
      }
      imu.push_back(sample);
    }
    require_increasing(imu_stamps, lines, imu_csv);
    imu_sensor.type = dataset::SensorType::Imu;
    imu_sensor.name = "imu0";
    imu_sensor.rate_hz = yaml.rate_hz;
    imu_sensor.T_body_sensor = yaml.T_BS;
    imu_sensor.imu = yaml.noise;
  }
  if (cameras.empty() && !has_imu)
    throw UserError(mav0.string() + ": not an EuRoC mav0 directory (no camN/data.csv, no imu0/data.csv)");

  // Ground truth.
  const fs::path gt_dir = mav0 / "state_groundtruth_estimate0";
  Trajectory gt;
  dataset::SensorDesc gt_sensor;
  if (fs::is_regular_file(gt_dir / "data.csv", ec)) {
    gt = read_euroc(gt_dir / "data.csv");
    gt_sensor.type = dataset::SensorType::GtTrajectory;
    gt_sensor.name = "groundtruth";
    gt_sensor.rate_hz = nominal_rate_hz(gt.stamps_ns);
    if (fs::is_regular_file(gt_dir / "sensor.yaml", ec))
      gt_sensor.T_body_sensor = read_euroc_sensor_yaml(gt_dir / "sensor.yaml", EurocSensorKind::Other).T_BS;
  }

  read_files.insert(read_files.end(), {imu_csv, mav0 / "imu0" / "sensor.yaml", gt_dir / "data.csv", gt_dir / "sensor.yaml"});
  refuse_output_over_inputs(out, read_files, jobs);
  dataset::ContainerWriter writer(out, writer_options(options));
  for (const auto& cam : cameras) {
    SLAMPERF_CHECK(writer.add_sensor(cam) == names.size());
    names.push_back(cam.name);
  }
  uint16_t imu_id = 0, gt_id = 0;
  if (has_imu) {
    imu_id = writer.add_sensor(imu_sensor);
    names.push_back("imu0");
  }
  if (!gt.empty()) {
    gt_id = writer.add_sensor(gt_sensor);
    names.push_back("groundtruth");
  }
  write_metadata(writer, options,
                 {{"source-format", "euroc"}, {"source-directory", fs::absolute(mav0).lexically_normal().string()}});

  for (size_t k = 0; k < imu.size(); ++k)
    writer.add_frame(imu_id, imu_stamps[k], {reinterpret_cast<const uint8_t*>(&imu[k]), sizeof(imu[k])});
  if (has_imu) summary.frames_per_sensor["imu0"] = imu.size();
  if (!gt.empty()) summary.frames_per_sensor["groundtruth"] = write_ground_truth(writer, gt_id, gt.stamps_ns, gt);
  write_images(writer, jobs, names, options, summary);
  writer.finish();
  return summary;
}

}  // namespace slamperf::convert
