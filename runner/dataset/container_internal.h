// The state behind Container, shared by reader.cpp and validate.cpp (not part of the API).
#pragma once

#include <vector>

#include "runner/dataset/container.h"
#include "runner/dataset/file_source.h"
#include "runner/dataset/sensor_table.h"

namespace slamperf::dataset {

// Largest raw frame accepted (a 16384x16384 RGB8 image is 768 MiB): bounds the allocation a
// hostile index can request.
inline constexpr uint64_t kMaxFrameBytes = uint64_t{1} << 30;

struct ContainerAccess {
  using Impl = Container::Impl;
  static const Impl& impl(const Container& c) { return *c.impl_; }
};

struct Container::Impl {
  explicit Impl(FileSource s) : source(std::move(s)) {}
  FileSource source;
  std::filesystem::path path;
  ReadMode mode = ReadMode::Mmap;
  uint32_t format_version = 0;
  uint64_t data_end = 0;  // end of the frame records = start of the sensor table
  std::vector<SensorDesc> sensors;
  Metadata metadata;
  std::vector<FrameEntry> entries;                // offset = payload offset
  std::vector<std::vector<uint32_t>> per_sensor;  // indices into entries
};

}  // namespace slamperf::dataset
