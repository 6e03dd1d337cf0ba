// `slamperf info <file> [--json]`: what a container holds — sensors with every parameter,
// frames per sensor, time span, ground truth, compression and size. Reads only the index.
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/common/printable.h"
#include "runner/dataset/container.h"
#include "runner/dataset/format.h"

namespace po = boost::program_options;
using nlohmann::ordered_json;

namespace slamperf::dataset {
namespace {

struct SensorStats {
  size_t frames = 0;
  int64_t first_ns = 0, last_ns = 0;
  uint64_t stored_bytes = 0, raw_bytes = 0;
  size_t by_codec[3] = {0, 0, 0};
};

double ratio(uint64_t raw, uint64_t stored) { return stored ? static_cast<double>(raw) / static_cast<double>(stored) : 1.0; }

ordered_json sensor_json(const SensorDesc& s, const SensorStats& st) {
  ordered_json j;
  j["id"] = s.id;
  j["name"] = s.name;
  j["type"] = to_string(s.type);
  j["schema_version"] = format::schema_version(s.type);
  j["rate_hz"] = s.rate_hz;
  j["T_body_sensor"] = s.T_body_sensor;
  if (format::is_camera(s.type)) {
    const CameraModel& c = s.camera;
    ordered_json cam;
    cam["width"] = c.width;
    cam["height"] = c.height;
    cam["pixel_format"] = to_string(c.pixel_format);
    cam["fx"] = c.fx;
    cam["fy"] = c.fy;
    cam["cx"] = c.cx;
    cam["cy"] = c.cy;
    cam["distortion"] = to_string(c.distortion);
    cam["distortion_coeffs"] = c.distortion_coeffs;
    if (s.type == SensorType::Depth) cam["depth_scale"] = c.depth_scale;
    j["camera"] = cam;
  }
  if (s.type == SensorType::Imu)
    j["imu"] = {{"gyro_noise_density", s.imu.gyro_noise_density},
                {"gyro_random_walk", s.imu.gyro_random_walk},
                {"accel_noise_density", s.imu.accel_noise_density},
                {"accel_random_walk", s.imu.accel_random_walk}};
  if (s.type == SensorType::Accelerometer)
    j["accelerometer"] = {{"gyroscope", false},
                          {"accel_noise_density", s.imu.accel_noise_density},
                          {"accel_random_walk", s.imu.accel_random_walk}};
  j["frame_count"] = st.frames;
  j["first_ns"] = st.first_ns;
  j["last_ns"] = st.last_ns;
  j["stored_bytes"] = st.stored_bytes;
  j["raw_bytes"] = st.raw_bytes;
  j["compression"] = {{"none", st.by_codec[0]}, {"lz4", st.by_codec[1]}, {"zstd", st.by_codec[2]}};
  return j;
}

void print_text(const Container& c, const std::vector<SensorStats>& stats, const ordered_json& j) {
  std::printf("%s: slamperf container, format version %u, %llu bytes\n", printable(c.path().string()).c_str(),
              c.format_version(),
              static_cast<unsigned long long>(c.file_size()));
  std::printf("frames: %zu, duration %.9f s (%lld .. %lld ns)\n", c.frame_count(), j["duration_s"].get<double>(),
              j["start_ns"].get<long long>(), j["end_ns"].get<long long>());
  std::printf("ground truth: trajectory %s, point cloud %s\n", j["ground_truth"]["trajectory"].get<bool>() ? "yes" : "no",
              j["ground_truth"]["pointcloud"].get<bool>() ? "yes" : "no");
  std::printf("compression: %llu bytes stored for %llu raw (ratio %.2f)\n",
              static_cast<unsigned long long>(j["stored_bytes"].get<uint64_t>()),
              static_cast<unsigned long long>(j["raw_bytes"].get<uint64_t>()), j["compression_ratio"].get<double>());
  std::printf("sensors:\n");
  for (const SensorDesc& s : c.sensors()) {
    const SensorStats& st = stats[s.id];
    std::printf("  [%u] %s (%s, schema %u): %zu frames, %.3f Hz nominal, %lld .. %lld ns\n", s.id, printable(s.name).c_str(),
                to_string(s.type), format::schema_version(s.type), st.frames, s.rate_hz,
                static_cast<long long>(st.first_ns), static_cast<long long>(st.last_ns));
    std::printf("      stored %llu bytes for %llu raw (ratio %.2f; frames none/lz4/zstd: %zu/%zu/%zu)\n",
                static_cast<unsigned long long>(st.stored_bytes), static_cast<unsigned long long>(st.raw_bytes),
                ratio(st.raw_bytes, st.stored_bytes), st.by_codec[0], st.by_codec[1], st.by_codec[2]);
    if (format::is_camera(s.type)) {
      const CameraModel& m = s.camera;
      std::printf("      %ux%u %s, fx %.9g fy %.9g cx %.9g cy %.9g, distortion %s [%.9g %.9g %.9g %.9g %.9g]\n",
                  m.width, m.height, to_string(m.pixel_format), m.fx, m.fy, m.cx, m.cy, to_string(m.distortion),
                  m.distortion_coeffs[0], m.distortion_coeffs[1], m.distortion_coeffs[2], m.distortion_coeffs[3],
                  m.distortion_coeffs[4]);
      if (s.type == SensorType::Depth) std::printf("      depth scale %.9g units per metre\n", m.depth_scale);
    }
    if (s.type == SensorType::Imu)
      std::printf("      gyro noise %.6g rad/s/sqrt(Hz), gyro random walk %.6g, accel noise %.6g m/s^2/sqrt(Hz), "
                  "accel random walk %.6g\n",
                  s.imu.gyro_noise_density, s.imu.gyro_random_walk, s.imu.accel_noise_density, s.imu.accel_random_walk);
    if (s.type == SensorType::Accelerometer)
      std::printf("      accelerometer only (no gyroscope), accel noise %.6g m/s^2/sqrt(Hz), accel random walk %.6g\n",
                  s.imu.accel_noise_density, s.imu.accel_random_walk);
    const auto& T = s.T_body_sensor;
    std::printf("      T_body_sensor [%.6g %.6g %.6g %.6g; %.6g %.6g %.6g %.6g; %.6g %.6g %.6g %.6g; %.6g %.6g %.6g %.6g]\n",
                T[0], T[1], T[2], T[3], T[4], T[5], T[6], T[7], T[8], T[9], T[10], T[11], T[12], T[13], T[14], T[15]);
  }
  if (!c.metadata().empty()) {
    std::printf("metadata:\n");
    for (const auto& [k, v] : c.metadata()) std::printf("  %s: %s\n", printable(k).c_str(), printable(v).c_str());
  }
}

int run_info(cli::Invocation& command) {
  std::string file;
  bool json = false;
  command.usage("<file> [--json]");
  command.add_options()("json", po::bool_switch(&json), "print JSON (keys documented in docs/dataset.md)");
  command.positional("file", po::value(&file)->required(), "container file");
  if (!command.parse()) return 0;

  const Container c = Container::open(file);
  std::vector<SensorStats> stats(c.sensors().size());
  uint64_t stored = 0, raw = 0;
  for (size_t i = 0; i < c.frame_count(); ++i) {
    const FrameEntry& e = c.frame(i);
    SensorStats& st = stats[e.sensor_id];
    if (st.frames++ == 0) st.first_ns = e.timestamp_ns;
    st.last_ns = e.timestamp_ns;
    st.stored_bytes += e.stored_size;
    st.raw_bytes += e.raw_size;
    ++st.by_codec[static_cast<size_t>(e.compression)];
    stored += e.stored_size;
    raw += e.raw_size;
  }
  // The time span of the sequence: a ground-truth point cloud (by convention at t = 0) is not
  // part of it, or a TUM sequence would last 1.3e9 s.
  int64_t start = 0, end = 0;
  bool any = false;
  for (size_t i = 0; i < c.frame_count(); ++i) {
    const FrameEntry& e = c.frame(i);
    if (c.sensors()[e.sensor_id].type == SensorType::GtPointCloud) continue;
    if (!any) start = e.timestamp_ns;
    end = e.timestamp_ns;
    any = true;
  }

  ordered_json j;
  j["file"] = c.path().string();
  j["format_version"] = c.format_version();
  j["file_size"] = c.file_size();
  j["frame_count"] = c.frame_count();
  j["start_ns"] = start;
  j["end_ns"] = end;
  j["duration_s"] = static_cast<double>(end - start) * 1e-9;
  j["ground_truth"] = {{"trajectory", c.find_sensor(SensorType::GtTrajectory) != nullptr},
                       {"pointcloud", c.find_sensor(SensorType::GtPointCloud) != nullptr}};
  j["stored_bytes"] = stored;
  j["raw_bytes"] = raw;
  j["compression_ratio"] = ratio(raw, stored);
  ordered_json sensors = ordered_json::array();
  for (const SensorDesc& s : c.sensors()) sensors.push_back(sensor_json(s, stats[s.id]));
  j["sensors"] = sensors;
  ordered_json meta = ordered_json::object();
  for (const auto& [k, v] : c.metadata()) meta[k] = v;
  j["metadata"] = meta;

  if (json) {
    escape_invalid_utf8(j);  // names are bytes: recorded as run's result files record them
    std::cout << j.dump(2, ' ', false, ordered_json::error_handler_t::replace) << "\n";
  } else {
    print_text(c, stats, j);
  }
  return 0;
}

}  // namespace
}  // namespace slamperf::dataset

SLAMPERF_COMMAND("info", "describe a container: sensors, frames, duration, ground truth, size",
                 slamperf::dataset::run_info);
