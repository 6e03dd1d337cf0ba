// Small, deterministic containers of every sensor type, for tests, the fuzz seed corpus and
// examples. Payloads are smooth patterns (so lz4/zstd really compress them) with the frame
// number mixed in (so frames differ).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "runner/dataset/container.h"

namespace slamperf::dataset::testing {

inline constexpr SensorType kAllSensorTypes[] = {SensorType::Rgb, SensorType::Grey, SensorType::Depth,
                                                 SensorType::Imu, SensorType::GtTrajectory, SensorType::GtPointCloud};

// A fully parameterised description (intrinsics, distortion, extrinsics, noise, depth scale).
SensorDesc sample_sensor(SensorType type, uint32_t width = 16, uint32_t height = 12);
// The payload of frame `k` of `sensor` (point clouds: 40 points).
std::vector<uint8_t> sample_payload(const SensorDesc& sensor, int k);
// Timestamp of frame `k` of the sensor with id `id`: 1.5 s + k x 33.333333 ms + id ns, so
// sensors interleave and no two frames of a file share a timestamp.
int64_t sample_timestamp(uint16_t id, int k);

struct SampleSpec {
  std::vector<SensorType> types{std::begin(kAllSensorTypes), std::end(kAllSensorTypes)};
  int frames = 3;  // per sensor; point clouds always have one
  WriterOptions writer;
  uint32_t width = 16, height = 12;
};
// Writes the container and returns its sensors (ids assigned).
std::vector<SensorDesc> write_sample(const std::filesystem::path& path, const SampleSpec& spec = {});

std::vector<uint8_t> read_bytes(const std::filesystem::path& path);
void write_bytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);

}  // namespace slamperf::dataset::testing
