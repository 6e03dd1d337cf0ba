// On-disk constants and record sizes of the .spseq container (see FORMAT.md, byte by byte).
// Only the reader, the writer and validate include this; everyone else uses container.h.
#pragma once

#include <array>
#include <cstdint>

#include "runner/dataset/sensor.h"

namespace slamperf::dataset::format {

// File header: PNG-style magic (high bit + CR LF + ^Z catch text-mode and 7-bit mangling).
inline constexpr std::array<uint8_t, 8> kMagic = {0x89, 'S', 'P', 'S', 'E', 'Q', '\r', '\n'};
inline constexpr uint32_t kFormatVersion = 1;  // the newest version this build reads and writes
inline constexpr uint64_t kHeaderSize = 32;

// Four-byte tags, stored as little-endian uint32 (so the bytes read "FRAM", "TABL", ...).
constexpr uint32_t tag(char a, char b, char c, char d) {
  return static_cast<uint32_t>(static_cast<uint8_t>(a)) |
         static_cast<uint32_t>(static_cast<uint8_t>(b)) << 8 |
         static_cast<uint32_t>(static_cast<uint8_t>(c)) << 16 |
         static_cast<uint32_t>(static_cast<uint8_t>(d)) << 24;
}
inline constexpr uint32_t kFrameTag = tag('F', 'R', 'A', 'M');
inline constexpr uint32_t kTableTag = tag('T', 'A', 'B', 'L');
inline constexpr uint32_t kIndexTag = tag('I', 'N', 'D', 'X');
inline constexpr uint32_t kTrailerTag = tag('S', 'Q', 'E', 'N');

inline constexpr uint64_t kFrameHeaderSize = 48;
inline constexpr uint64_t kPayloadAlignment = 8;  // frame records start on 8-byte boundaries
inline constexpr uint64_t kIndexHeaderSize = 16;
inline constexpr uint64_t kIndexEntrySize = 48;
inline constexpr uint64_t kTableHeaderSize = 12;
inline constexpr uint64_t kTrailerSize = 48;

// Per-sensor-type schema version of the sensor record body (the newest this build knows).
inline constexpr uint16_t kCameraSchema = 1;
inline constexpr uint16_t kImuSchema = 1;
inline constexpr uint16_t kGtTrajectorySchema = 1;
inline constexpr uint16_t kGtPointCloudSchema = 1;
inline constexpr uint16_t kAccelerometerSchema = 1;
inline constexpr uint64_t kCameraBodySize = 4 + 4 + 1 + 1 + 2 + 4 * 8 + 5 * 8 + 8;  // 92
inline constexpr uint64_t kImuBodySize = 4 * 8;                                   // 32
inline constexpr uint64_t kAccelerometerBodySize = 2 * 8;                         // 16
inline constexpr uint64_t kSensorFixedSize = 2 + 1 + 1 + 2 + 2 + 8 + 16 * 8 + 4;  // 148, + name + body
inline constexpr uint16_t kMaxSensors = 256;
inline constexpr uint32_t kMaxNameLength = 255;

uint16_t schema_version(SensorType type);
uint64_t sensor_body_size(SensorType type);
bool is_camera(SensorType type);
bool is_valid_sensor_type(uint8_t raw);

constexpr uint64_t align_up(uint64_t value, uint64_t alignment) {
  return (value + alignment - 1) / alignment * alignment;
}

}  // namespace slamperf::dataset::format
