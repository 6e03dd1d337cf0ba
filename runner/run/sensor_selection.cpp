#include "runner/run/sensor_selection.h"

#include <algorithm>
#include <cstring>

#include "runner/common/error.h"
#include "runner/run/plugin_library.h"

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

constexpr uint32_t kGroundTruthBits =
    SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GT_TRAJECTORY) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GT_POINTCLOUD);

// What a declared set has delivered: ground truth never is, and stereo means grey cameras.
uint32_t delivered_bits(uint32_t set) {
  uint32_t bits = set & ~kGroundTruthBits;
  if (bits & SLAMPERF_SENSOR_BIT_STEREO) bits |= SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY);
  return bits;
}

// `sensors` in delivery order: rgb, grey, depth, imu, accelerometer.
SensorSelection make_selection(uint32_t set, const std::vector<const dataset::SensorDesc*>& sensors) {
  SLAMPERF_CHECK(!sensors.empty());
  SensorSelection sel;
  sel.set = set;
  for (const auto* s : sensors) {
    sel.sensor_ids.push_back(s->id);
    sel.infos.push_back(to_info(*s));
  }
  sel.primary = sel.sensor_ids.front();  // camera order: rgb, grey, depth, then imu, accelerometer
  const uint32_t bits = delivered_bits(set);
  bool rgb = bits & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB);
  bool grey = bits & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY);
  bool stereo = bits & SLAMPERF_SENSOR_BIT_STEREO;
  bool depth = bits & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH);
  bool imu = bits & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_IMU);
  bool accel = bits & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_ACCELEROMETER);
  sel.monocular = (rgb != grey) && !stereo && !depth && !imu && !accel;
  return sel;
}

std::string declared_sets(const std::vector<uint32_t>& sets, const char* separator) {
  std::string out;
  for (uint32_t set : sets) out += (out.empty() ? "" : separator) + sensor_set_to_string(set);
  return out;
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
    const uint32_t needed = set & ~kGroundTruthBits;
    if (needed == 0 || (needed & offered) != needed) continue;
    const uint32_t bits = delivered_bits(set);
    std::vector<const dataset::SensorDesc*> sensors;
    auto add = [&](SensorType type, size_t nth) {
      const dataset::SensorDesc* s = c.find_sensor(type, nth);
      SLAMPERF_CHECK(s != nullptr);
      sensors.push_back(s);
    };
    if (bits & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB)) add(SensorType::Rgb, 0);
    if (bits & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY)) add(SensorType::Grey, 0);
    if (bits & SLAMPERF_SENSOR_BIT_STEREO) add(SensorType::Grey, 1);
    if (bits & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH)) add(SensorType::Depth, 0);
    if (bits & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_IMU)) add(SensorType::Imu, 0);
    if (bits & SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_ACCELEROMETER)) add(SensorType::Accelerometer, 0);
    return make_selection(set, sensors);
  }
  throw UserError("dataset '" + c.path().string() + "' offers " + sensor_set_to_string(offered) +
                  " but " + plugin_label + " needs " + declared_sets(sets, " or "));
}

SensorSelection select_named_sensors(const dataset::Container& c, const std::vector<uint32_t>& sets,
                                     const std::vector<std::string>& names, const std::string& option,
                                     const std::string& plugin_label) {
  std::vector<const dataset::SensorDesc*> given;
  std::string described;
  for (const auto& name : names) {
    const dataset::SensorDesc* found = nullptr;
    for (const auto& s : c.sensors())
      if (!found && s.name == name) found = &s;
    if (!found) {
      std::string known;
      for (const auto& s : c.sensors()) known += (known.empty() ? "" : ", ") + s.name;
      throw UsageError(option + ": the dataset has no sensor '" + name + "' (it has: " + known + ")");
    }
    if (found->type == SensorType::GtTrajectory || found->type == SensorType::GtPointCloud)
      throw UsageError(option + ": '" + name + "' is ground truth, which is never delivered to a plugin");
    if (std::find(given.begin(), given.end(), found) != given.end())
      throw UsageError(option + ": sensor '" + name + "' is given twice");
    given.push_back(found);
    described += (described.empty() ? "" : ", ") + name + " (" + dataset::to_string(found->type) + ")";
  }
  // The set the given sensors form; more than one rgb, depth or imu, or more than two grey
  // cameras, form none a plugin can declare.
  std::vector<const dataset::SensorDesc*> ordered;
  uint32_t formed = 0;
  bool representable = true;
  for (SensorType type :
       {SensorType::Rgb, SensorType::Grey, SensorType::Depth, SensorType::Imu, SensorType::Accelerometer}) {
    size_t n = 0;
    for (const auto* s : given)
      if (s->type == type) {
        ordered.push_back(s);
        ++n;
      }
    if (n > 0) formed |= SLAMPERF_SENSOR_BIT(static_cast<uint32_t>(type));
    if (type == SensorType::Grey && n == 2) formed |= SLAMPERF_SENSOR_BIT_STEREO;
    representable = representable && n <= (type == SensorType::Grey ? 2u : 1u);
  }
  if (representable)
    for (uint32_t set : sets)
      if (delivered_bits(set) == formed) return make_selection(set, ordered);
  throw UsageError(option + ": the sensors given, " + described + ", form " +
                   (representable ? sensor_set_to_string(formed) : "no sensor set") + " but " + plugin_label +
                   " declares " + declared_sets(sets, " | "));
}

std::vector<std::string> sensor_names(const SensorSelection& selection) {
  std::vector<std::string> names;
  for (const auto& info : selection.infos) names.emplace_back(info.name ? info.name : "");
  return names;
}

}  // namespace slamperf::run
