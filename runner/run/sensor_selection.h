// Matching a plugin's sensor sets against what a dataset offers: the first set the dataset
// can serve wins; otherwise a UserError lists both sides. Or, with `--sensors`, the sensors the
// user named, which must form one of the plugin's sets.
#pragma once

#include <slamperf/plugin.h>

#include <cstdint>
#include <string>
#include <vector>

#include "runner/dataset/container.h"

namespace slamperf::run {

struct SensorSelection {
  uint32_t set = 0;                     // the chosen SLAMPERF_SENSOR_BIT set
  std::vector<uint16_t> sensor_ids;     // container sensor ids delivered to the plugin
  uint16_t primary = 0;                 // sensor whose frames define frame indices
  bool monocular = false;               // one camera, no depth, no stereo, no IMU: Sim(3)
  // Passed to init; `name` points into the container's sensor table.
  std::vector<slamperf_sensor_info> infos;
};

// `plugin_label` names the plugin in the error message.
SensorSelection select_sensors(const dataset::Container& container, const std::vector<uint32_t>& sets,
                               const std::string& plugin_label);

// The sensors named by the user (container sensor names), delivered in this order: rgb, grey
// cameras as given, depth, imu. Throws UsageError, starting with `option` (e.g. "--sensors
// orb=cam0"), for an unknown or repeated name, a ground-truth stream, or sensors that form no
// set of `sets`.
SensorSelection select_named_sensors(const dataset::Container& container, const std::vector<uint32_t>& sets,
                                     const std::vector<std::string>& names, const std::string& option,
                                     const std::string& plugin_label);

// Names of the selected sensors, in delivery order.
std::vector<std::string> sensor_names(const SensorSelection& selection);

// What the container offers, as a sensor-set bit mask.
uint32_t offered_sensor_bits(const dataset::Container& container);

}  // namespace slamperf::run
