#include "runner/convert/converter_common.h"

#include <cstdio>

#include "runner/common/error.h"
#include "runner/common/output_guard.h"
#include "runner/common/printable.h"
#include "runner/convert/text_table.h"

namespace slamperf::convert {
namespace fs = std::filesystem;

void emit_warning(const ConvertOptions& options, const std::string& line) {
  if (options.warn)
    options.warn(line);
  else
    std::fprintf(stderr, "slamperf convert: warning: %s\n", printable(line).c_str());
}

void require_directory(const fs::path& dir, const std::string& what) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    const bool exists = fs::exists(dir, ec);
    throw UserError(dir.string() + ": " + what + (exists ? " is not a directory" : " directory not found"));
  }
}

fs::path require_file(const fs::path& dir, const std::string& name, const std::string& layout) {
  fs::path file = dir / name;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw UserError(dir.string() + ": no " + name + " (" + layout + " layout)");
  return file;
}

dataset::WriterOptions writer_options(const ConvertOptions& options) {
  dataset::WriterOptions w;
  w.compression = options.image_compression;
  w.level = options.compression_level;
  return w;
}

fs::path dataset_entry(const fs::path& base, const std::string& entry, const fs::path& index, size_t line) {
  const fs::path p(entry);
  if (p.is_absolute())
    throw UserError(where(index, line) + ": '" + entry + "' is an absolute path; the files of a dataset are named "
                    "relative to it");
  for (const auto& part : p)
    if (part == "..")
      throw UserError(where(index, line) + ": '" + entry + "' leads out of the dataset directory ('..')");
  return base / p;
}

void refuse_output_over_inputs(const fs::path& out, std::vector<fs::path> files, const std::vector<ImageJob>& jobs) {
  files.reserve(files.size() + jobs.size());
  for (const ImageJob& job : jobs) files.push_back(job.file);
  slamperf::refuse_output_over_inputs(out, files);
}

void require_increasing(std::span<const int64_t> stamps, std::span<const size_t> lines,
                        const fs::path& file) {
  for (size_t i = 1; i < stamps.size(); ++i)
    if (stamps[i] <= stamps[i - 1])
      throw UserError(where(file, lines[i]) + ": timestamp is not after the previous one (line " +
                      std::to_string(lines[i - 1]) + ")");
}

double nominal_rate_hz(std::span<const int64_t> stamps) {
  if (stamps.size() < 2 || stamps.back() <= stamps.front()) return 0;
  return static_cast<double>(stamps.size() - 1) * 1e9 / static_cast<double>(stamps.back() - stamps.front());
}

dataset::PoseSample to_pose_sample(const Eigen::Isometry3d& pose) {
  dataset::PoseSample s{};
  const Eigen::Vector3d t = pose.translation();
  Eigen::Quaterniond q(pose.rotation());
  q.normalize();
  // q and -q are the same rotation; store the one with w >= 0 so output is canonical.
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  s.t[0] = t.x(), s.t[1] = t.y(), s.t[2] = t.z();
  s.q[0] = q.x(), s.q[1] = q.y(), s.q[2] = q.z(), s.q[3] = q.w();
  return s;
}

dataset::Matrix4 to_matrix4(const Eigen::Isometry3d& pose) {
  dataset::Matrix4 m{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[static_cast<size_t>(r * 4 + c)] = pose.matrix()(r, c);
  return m;
}

ImageSize probe_image(const ImageJob& job) {
  std::vector<uint8_t> pixels;
  return decode_image(job.file, job.format, {}, job.origin, pixels);
}

uint64_t write_ground_truth(dataset::ContainerWriter& writer, uint16_t sensor_id,
                            std::span<const int64_t> stamps, const Trajectory& trajectory) {
  SLAMPERF_CHECK(stamps.size() == trajectory.size());
  for (size_t i = 0; i < trajectory.size(); ++i) {
    const dataset::PoseSample sample = to_pose_sample(trajectory.poses[i]);
    writer.add_frame(sensor_id, stamps[i],
                     {reinterpret_cast<const uint8_t*>(&sample), sizeof(sample)});
  }
  return trajectory.size();
}

void write_images(dataset::ContainerWriter& writer, const std::vector<ImageJob>& jobs,
                  const std::vector<std::string>& sensor_names, const ConvertOptions& options,
                  ConvertSummary& summary) {
  std::vector<uint64_t> counts(sensor_names.size(), 0);
  uint64_t bytes = 0;
  decode_in_order(jobs, options.decode_threads, [&](const ImageJob& job, std::span<const uint8_t> pixels) {
    writer.add_frame(job.sensor_id, job.timestamp_ns, pixels);
    if (job.sensor_id < counts.size()) ++counts[job.sensor_id];
    bytes += pixels.size();
  });
  for (size_t id = 0; id < sensor_names.size(); ++id)
    if (counts[id] > 0) summary.frames_per_sensor[sensor_names[id]] += counts[id];
  summary.image_bytes_decoded += bytes;
}

void write_metadata(dataset::ContainerWriter& writer, const ConvertOptions& options,
                    const std::vector<std::pair<std::string, std::string>>& extra) {
  for (const auto& [key, value] : options.metadata) writer.set_metadata(key, value);
  for (const auto& [key, value] : extra) writer.set_metadata(key, value);
}

size_t drop_missing_files(std::vector<ImageJob>& jobs) {
  const size_t before = jobs.size();
  std::erase_if(jobs, [](const ImageJob& job) {
    std::error_code ec;
    return !fs::exists(job.file, ec);
  });
  return before - jobs.size();
}

}  // namespace slamperf::convert
