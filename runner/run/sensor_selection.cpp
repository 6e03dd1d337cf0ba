#include "run/sensor_selection.h"

#include <cstring>

#include "common/error.h"
#include "run/plugin_library.h"

namespace slamperf::run {
namespace {

using dataset::SensorType;

size_t count_of(const dataset::Container& c, SensorType type) {
  size_t n = 0;
  for (const auto& s : c.sensors()) n += s.type == type ? 1 : 0;
  return n;
}

slamperf_sensor_info to_info(const dataset::SensorDesc& s) {
  slamperf_sensor_info info{};
  info.struct_size = sizeof(info);
  info.id = s.id;
  info.type = static_cast<uint32_t>(s.type);
  info.name = s.name.c_str();
  info.rate_hz = s.rate_hz;
  std::memcpy(info.T_body_sensor, s.T_body_sensor.data(), sizeof(info.T_body_sensor));
  info.camera.width = s.camera.width;
  info.camera.height = s.camera.height;
  info.camera.pixel_format = static_cast<uint32_t>(s.camera.pixel_format);
  info.camera.distortion_model = static_cast<uint32_t>(s.camera.distortion);
  info.camera.fx = s.camera.fx;
  info.camera.fy = s.camera.fy;
  info.camera.cx = s.camera.cx;
  info.camera.cy = s.camera.cy;
  for (size_t i = 0; i < 5; ++i) info.camera.distortion[i] = s.camera.distortion_coeffs[i];
  info.camera.depth_scale = s.camera.depth_scale;
  info.imu.gyro_noise_density = s.imu.gyro_noise_density;
  info.imu.gyro_random_walk = s.imu.gyro_random_walk;
  info.imu.accel_noise_density = s.imu.accel_noise_density;
  info.imu.accel_random_walk = s.imu.accel_random_walk;
  return info;
}

}  // namespace

uint32_t offered_sensor_bits(const dataset::Container& c) {
  uint32_t bits = 0;
  for (uint32_t t = 0; t < SLAMPERF_SENSOR_GT_TRAJECTORY; ++t)
    if (count_of(c, static_cast<SensorType>(t)) > 0) bits |= SLAMPERF_SENSOR_BIT(t);
  if (count_of(c, SensorType::Accelerometer) > 0) bits |= SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_ACCELEROMETER);
  if (count_of(c, SensorType::Grey) >= 2) bits |= SLAMPERF_SENSOR_BIT_STEREO;
  return bits;
}

SensorSelection select_sensors(const dataset::Container& c, const std::vector<uint32_t>& sets,
                               const std::string& plugin_label) {
  const uint32_t offered = offered_sensor_bits(c);
  for (uint32_t set : sets) {
    // Ground truth is never delivered, so a set asking for it can still be served.
    uint32_t needed = set & ~(SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GT_TRAJECTORY) |
                              SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GT_POINTCLOUD));
    if (needed == 0 || (needed & offered) != needed) continue;
    SensorSelection sel;
    sel.set = set;
    auto add = [&](SensorType type, size_t nth) {
      const dataset::SensorDesc* s = c.find_sensor(type, nth);
      SLAMPERF_CHECK(s != nullptr);
      sel.sensor_ids.push_back(s->id);
      sel.infos.push_back(to_info(*s));
    };
    bool rgb = needed & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB);
    bool grey = needed & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY);
    bool stereo = needed & SLAMPERF_SENSOR_BIT_STEREO;
    bool depth = needed & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH);
    bool imu = needed & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_IMU);
    bool accel = needed & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_ACCELEROMETER);
    if (rgb) add(SensorType::Rgb, 0);
    if (grey || stereo) add(SensorType::Grey, 0);
    if (stereo) add(SensorType::Grey, 1);
    if (depth) add(SensorType::Depth, 0);
    if (imu) add(SensorType::Imu, 0);
    if (accel) add(SensorType::Accelerometer, 0);
    sel.primary = sel.sensor_ids.front();  // camera order: rgb, grey, depth, then imu, accelerometer
    sel.monocular = (rgb != grey) && !stereo && !depth && !imu && !accel;
    return sel;
  }
  std::string wanted;
  for (uint32_t set : sets) wanted += (wanted.empty() ? "" : " or ") + sensor_set_to_string(set);
  throw UserError("dataset '" + c.path().string() + "' offers " + sensor_set_to_string(offered) +
                  " but " + plugin_label + " needs " + wanted);
}

}  // namespace slamperf::run
