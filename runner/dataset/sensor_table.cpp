#include "runner/dataset/sensor_table.h"

#include <cmath>

#include "runner/dataset/format.h"
#include "runner/dataset/payload_layout.h"

namespace slamperf::dataset {
namespace {

bool finite(double v) { return std::isfinite(v); }

template <typename Range>
bool all_finite(const Range& r) {
  for (double v : r)
    if (!finite(v)) return false;
  return true;
}

std::string camera_problem(const SensorDesc& s) {
  const CameraModel& c = s.camera;
  if (c.pixel_format != expected_pixel_format(s.type))
    return std::string("pixel format ") + to_string(c.pixel_format) + " does not fit a " + to_string(s.type) +
           " camera (expected " + to_string(expected_pixel_format(s.type)) + ")";
  if (c.width == 0 || c.height == 0 || c.width > kMaxImageSide || c.height > kMaxImageSide)
    return "image size " + std::to_string(c.width) + "x" + std::to_string(c.height) + " outside 1.." +
           std::to_string(kMaxImageSide);
  if (!finite(c.fx) || !finite(c.fy) || !finite(c.cx) || !finite(c.cy) || c.fx == 0 || c.fy == 0)
    return "intrinsics fx fy cx cy must be finite, with fx and fy non-zero";
  if (c.distortion != Distortion::None && c.distortion != Distortion::RadTan &&
      c.distortion != Distortion::Equidistant)
    return "unknown distortion model " + std::to_string(static_cast<int>(c.distortion));
  if (!all_finite(c.distortion_coeffs)) return "distortion coefficients must be finite";
  if (s.type == SensorType::Depth && !(finite(c.depth_scale) && c.depth_scale > 0))
    return "depth_scale (raw units per metre) must be > 0";
  return {};
}

}  // namespace

std::string sensor_problem(const SensorDesc& s) {
  if (!format::is_valid_sensor_type(static_cast<uint8_t>(s.type)))
    return "unknown sensor type " + std::to_string(static_cast<int>(s.type));
  if (s.name.empty() || s.name.size() > format::kMaxNameLength)
    return "name must have 1.." + std::to_string(format::kMaxNameLength) + " bytes";
  if (!finite(s.rate_hz) || s.rate_hz < 0) return "rate_hz must be finite and >= 0";
  if (!all_finite(s.T_body_sensor)) return "T_body_sensor must be finite";
  if (format::is_camera(s.type)) return camera_problem(s);
  if (s.type == SensorType::Imu) {
    const ImuNoise& n = s.imu;
    for (double v : {n.gyro_noise_density, n.gyro_random_walk, n.accel_noise_density, n.accel_random_walk})
      if (!finite(v) || v < 0) return "IMU noise parameters must be finite and >= 0";
  }
  if (s.type == SensorType::Accelerometer) {
    for (double v : {s.imu.accel_noise_density, s.imu.accel_random_walk})
      if (!finite(v) || v < 0) return "accelerometer noise parameters must be finite and >= 0";
  }
  return {};
}

void encode_sensor_table(const std::vector<SensorDesc>& sensors, const Metadata& metadata,
                         std::vector<uint8_t>& out) {
  ByteWriter w(out);
  w.u32(format::kTableTag);
  w.u16(static_cast<uint16_t>(sensors.size()));
  w.u16(0);
  w.u32(static_cast<uint32_t>(metadata.size()));
  for (const SensorDesc& s : sensors) {
    w.u16(s.id);
    w.u8(static_cast<uint8_t>(s.type));
    w.u8(0);
    w.u16(format::schema_version(s.type));
    w.u16(static_cast<uint16_t>(s.name.size()));
    w.f64(s.rate_hz);
    for (double v : s.T_body_sensor) w.f64(v);
    w.u32(static_cast<uint32_t>(format::sensor_body_size(s.type)));
    w.text(s.name);
    if (format::is_camera(s.type)) {
      const CameraModel& c = s.camera;
      w.u32(c.width);
      w.u32(c.height);
      w.u8(static_cast<uint8_t>(c.pixel_format));
      w.u8(static_cast<uint8_t>(c.distortion));
      w.u16(0);
      for (double v : {c.fx, c.fy, c.cx, c.cy}) w.f64(v);
      for (double v : c.distortion_coeffs) w.f64(v);
      w.f64(c.depth_scale);
    } else if (s.type == SensorType::Imu) {
      w.f64(s.imu.gyro_noise_density);
      w.f64(s.imu.gyro_random_walk);
      w.f64(s.imu.accel_noise_density);
      w.f64(s.imu.accel_random_walk);
    } else if (s.type == SensorType::Accelerometer) {
      w.f64(s.imu.accel_noise_density);
      w.f64(s.imu.accel_random_walk);
    }
  }
  for (const auto& [key, value] : metadata) {
    w.u32(static_cast<uint32_t>(key.size()));
    w.text(key);
    w.u32(static_cast<uint32_t>(value.size()));
    w.text(value);
  }
}

void decode_sensor_table(ByteReader& in, std::vector<SensorDesc>& sensors, Metadata& metadata) {
  const uint64_t table_start = in.offset();
  if (in.u32() != format::kTableTag) in.fail_at(table_start, "sensor table tag 'TABL' missing");
  const uint16_t count = in.u16();
  in.u16();  // reserved
  const uint32_t metadata_count = in.u32();
  if (count > format::kMaxSensors)
    in.fail_at(table_start + 4, std::to_string(count) + " sensors, more than the limit of " +
                                    std::to_string(format::kMaxSensors));
  sensors.clear();
  for (uint16_t i = 0; i < count; ++i) {
    const uint64_t at = in.offset();
    SensorDesc s;
    s.id = in.u16();
    const uint8_t type = in.u8();
    in.u8();  // reserved
    const uint16_t schema = in.u16();
    const uint16_t name_length = in.u16();
    s.rate_hz = in.f64();
    for (double& v : s.T_body_sensor) v = in.f64();
    const uint32_t body_size = in.u32();
    if (s.id != i) in.fail_at(at, "sensor record " + std::to_string(i) + " has id " + std::to_string(s.id));
    if (!format::is_valid_sensor_type(type))
      in.fail_at(at + 2, "sensor " + std::to_string(i) + " has unknown type " + std::to_string(type) +
                             " (written by a newer slamperf? this build knows types 0.." +
                             std::to_string(static_cast<int>(kLastSensorType)) + ")");
    s.type = static_cast<SensorType>(type);
    const uint16_t known = format::schema_version(s.type);
    if (schema > known)
      in.fail_at(at + 4, "sensor " + std::to_string(i) + " (" + to_string(s.type) + ") has schema version " +
                             std::to_string(schema) + ", newer than the " + std::to_string(known) +
                             " this build reads; upgrade slamperf");
    if (schema == 0) in.fail_at(at + 4, "sensor " + std::to_string(i) + " has schema version 0");
    if (body_size != format::sensor_body_size(s.type))
      in.fail_at(at + format::kSensorFixedSize - 4,
                 "sensor " + std::to_string(i) + " body is " + std::to_string(body_size) + " bytes, expected " +
                     std::to_string(format::sensor_body_size(s.type)) + " for " + to_string(s.type));
    s.name = in.text(name_length);
    if (format::is_camera(s.type)) {
      CameraModel& c = s.camera;
      c.width = in.u32();
      c.height = in.u32();
      c.pixel_format = static_cast<PixelFormat>(in.u8());
      c.distortion = static_cast<Distortion>(in.u8());
      in.u16();  // reserved
      c.fx = in.f64();
      c.fy = in.f64();
      c.cx = in.f64();
      c.cy = in.f64();
      for (double& v : c.distortion_coeffs) v = in.f64();
      c.depth_scale = in.f64();
    } else if (s.type == SensorType::Imu) {
      s.imu.gyro_noise_density = in.f64();
      s.imu.gyro_random_walk = in.f64();
      s.imu.accel_noise_density = in.f64();
      s.imu.accel_random_walk = in.f64();
    } else if (s.type == SensorType::Accelerometer) {
      s.imu.accel_noise_density = in.f64();
      s.imu.accel_random_walk = in.f64();
    }
    if (std::string problem = sensor_problem(s); !problem.empty())
      in.fail_at(at, "sensor " + std::to_string(i) + " ('" + s.name + "'): " + problem);
    sensors.push_back(std::move(s));
  }
  metadata.clear();
  for (uint32_t i = 0; i < metadata_count; ++i) {
    // No reserve(metadata_count): the count is untrusted; reads fail at the section end.
    std::string key = in.text(in.u32());
    std::string value = in.text(in.u32());
    metadata.emplace_back(std::move(key), std::move(value));
  }
  if (in.remaining() != 0)
    in.fail(std::to_string(in.remaining()) + " unexpected bytes at the end of the sensor table");
}

}  // namespace slamperf::dataset
