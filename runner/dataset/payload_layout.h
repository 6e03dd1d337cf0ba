// The payload size a frame of a sensor must have (layouts documented in sensor.h).
// Checked by the writer on every add_frame, by the reader on open, and by validate.
#pragma once

#include <cstdint>
#include <string>

#include "runner/dataset/sensor.h"

namespace slamperf::dataset {

// Bytes of one frame; 0 for variable-size payloads (GtPointCloud: a multiple of 12).
uint64_t fixed_payload_size(const SensorDesc& sensor);
// Empty if `size` is a valid payload size for `sensor`, else the reason ("expected ... bytes").
std::string payload_size_problem(const SensorDesc& sensor, uint64_t size);
// The pixel format a camera of this type must use (None for non-camera sensors).
PixelFormat expected_pixel_format(SensorType type);

}  // namespace slamperf::dataset
