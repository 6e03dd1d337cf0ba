// The slamperf sequence container (.spseq): one validated file per sequence.
//
// On-disk layout, byte order and versioning are documented in runner/dataset/FORMAT.md.
// In short: header (magic, format version) | frames (header + payload, optional lz4/zstd,
// CRC32 of the raw and of the stored bytes) | sensor table | footer index (one entry per
// frame) | trailer pointing at the index. The index makes frame counts, per-sensor lists and any frame O(1).
//
// The reader never trusts the file: every offset and size is bounds-checked and every error
// is a UserError naming the file and byte offset.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "runner/dataset/sensor.h"

namespace slamperf::dataset {

enum class Compression : uint8_t { None = 0, Lz4 = 1, Zstd = 2 };
const char* to_string(Compression c);  // "none", "lz4", "zstd"
Compression parse_compression(const std::string& name);  // throws UserError

// Location and size of one frame, from the footer index.
struct FrameEntry {
  int64_t timestamp_ns = 0;
  uint16_t sensor_id = 0;
  Compression compression = Compression::None;
  uint64_t offset = 0;       // byte offset of the stored payload in the file
  uint64_t stored_size = 0;  // bytes on disk
  uint64_t raw_size = 0;     // bytes after decompression
  uint32_t crc32 = 0;        // CRC32 (IEEE) of the raw payload
  uint32_t stored_crc32 = 0; // CRC32 of the stored bytes (== crc32 when uncompressed); read() checks this one
};

struct WriterOptions {
  // Applies to images and point clouds; IMU samples and poses are tiny and always stored raw.
  Compression compression = Compression::None;
  int level = 0;  // 0 = the codec's default
  // A frame is stored compressed only if that saves at least this fraction of its size;
  // otherwise raw (zero-copy in mmap, nothing to decode): noise barely compresses.
  double min_saving = 0.125;
};

// Writes a container. Usage: add sensors, then frames (sensors interleaved in any order, each
// sensor's in time order; the index is sorted by timestamp then sensor id), then finish().
// Writing goes to "<path>.partial" and is renamed on finish(), so a crashed conversion never
// leaves a file that looks complete.
class ContainerWriter {
 public:
  ContainerWriter(const std::filesystem::path& path, WriterOptions options = {});
  ~ContainerWriter();  // without finish(): removes the partial file
  ContainerWriter(const ContainerWriter&) = delete;
  ContainerWriter& operator=(const ContainerWriter&) = delete;

  // Returns the sensor id. Only before the first frame; throws UserError for an invalid
  // description or more than format::kMaxSensors sensors.
  uint16_t add_sensor(SensorDesc sensor);
  // Throws UserError if the payload size does not match the sensor's layout, or if the
  // timestamp is not strictly greater than the previous one of the same sensor.
  void add_frame(uint16_t sensor_id, int64_t timestamp_ns, std::span<const uint8_t> payload);
  // Free-form key/value metadata (source dataset, converter, command line).
  void set_metadata(const std::string& key, const std::string& value);
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

enum class ReadMode {
  Mmap,    // whole file mapped read-only; uncompressed payloads are zero-copy
  Stream,  // pread() into the caller's buffer; for slow storage or huge files
};

// Reads a container, recognised by its magic whatever the file is called.
class Container {
 public:
  // Throws UserError (file, offset, reason) on a missing, truncated, corrupt file or one of an
  // unknown newer version.
  static Container open(const std::filesystem::path& path, ReadMode mode = ReadMode::Mmap);
  // True if the file starts with the container magic (cheap; no validation).
  static bool is_container(const std::filesystem::path& path);
  // Reads a container held in memory (fuzzing, tests); behaves like Mmap mode, with `name`
  // standing for the file name in error messages.
  static Container open_buffer(std::vector<uint8_t> bytes, const std::string& name);

  Container(Container&&) noexcept;
  Container& operator=(Container&&) noexcept;
  ~Container();

  const std::filesystem::path& path() const;
  uint32_t format_version() const;
  uint64_t file_size() const;
  ReadMode mode() const;

  const std::vector<SensorDesc>& sensors() const;
  const SensorDesc* find_sensor(SensorType type, size_t nth = 0) const;  // nullptr if none
  const std::vector<std::pair<std::string, std::string>>& metadata() const;

  // All frames, sorted by (timestamp, sensor id).
  size_t frame_count() const;
  const FrameEntry& frame(size_t index) const;
  // Indices (into the global list) of one sensor's frames, in time order.
  std::span<const uint32_t> frames_of(uint16_t sensor_id) const;

  // Payload of a frame, decompressed and CRC-checked (the CRC of the stored bytes, checked
  // before decoding: cheaper than the raw CRC for compressed frames, and as strong, since
  // decoding is deterministic; validate() checks both). Zero-copy (the span points into the
  // mapping) for uncompressed frames in Mmap mode; otherwise decoded into `scratch`, which
  // is resized as needed (reuse it across calls to avoid allocation).
  std::span<const uint8_t> read(size_t index, std::vector<uint8_t>& scratch) const;
  // Same without the CRC check (validate(), which checks both CRCs itself).
  std::span<const uint8_t> read_unchecked(size_t index, std::vector<uint8_t>& scratch) const;

  // Convenience for ground truth.
  std::vector<std::pair<int64_t, PoseSample>> ground_truth() const;  // empty if none
  // x y z triplets of the first ground-truth point cloud's frames (world frame); empty if none.
  std::vector<float> ground_truth_points() const;

 private:
  struct Impl;
  friend struct ContainerAccess;  // validate.cpp reads the frame records behind the index
  explicit Container(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Result of `slamperf validate`: one verdict per check, with the reason when it failed.
struct ValidationCheck {
  std::string name;    // "structure", "index", "ordering", "payload-sizes", "crc", "ground-truth"
  bool ok = true;
  std::string detail;  // first problem found (file offset, frame index), or a summary
};
std::vector<ValidationCheck> validate(const Container& container);

}  // namespace slamperf::dataset
