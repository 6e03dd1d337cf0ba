// Encoding of the sensor table section (sensors + metadata), and the rules a sensor
// description must satisfy — shared by the writer (refuses bad sensors) and the reader
// (refuses bad files).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "runner/dataset/little_endian.h"
#include "runner/dataset/sensor.h"

namespace slamperf::dataset {

using Metadata = std::vector<std::pair<std::string, std::string>>;

inline constexpr uint32_t kMaxImageSide = 16384;

// Empty if the description can be stored, else the reason (e.g. "depth_scale must be > 0").
std::string sensor_problem(const SensorDesc& sensor);

// Appends the whole table section (header, sensors, metadata) to `out`.
void encode_sensor_table(const std::vector<SensorDesc>& sensors, const Metadata& metadata,
                         std::vector<uint8_t>& out);

// Decodes a table section; throws UserError "<file>: offset <n>: <reason>" on any problem,
// including a sensor schema version newer than this build knows.
void decode_sensor_table(ByteReader& in, std::vector<SensorDesc>& sensors, Metadata& metadata);

}  // namespace slamperf::dataset
