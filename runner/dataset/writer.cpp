// ContainerWriter: frames are appended as they come; sensor table, sorted index and trailer
// are written by finish(). Everything goes to "<path>.partial", renamed at the very end.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "runner/common/error.h"
#include "runner/dataset/codec.h"
#include "runner/dataset/container.h"
#include "runner/dataset/crc32.h"
#include "runner/dataset/format.h"
#include "runner/dataset/frame_record.h"
#include "runner/dataset/payload_layout.h"
#include "runner/dataset/sensor_table.h"

namespace slamperf::dataset {
namespace {

// Images and point clouds are worth compressing; IMU samples and poses (24-56 bytes) are not.
bool compressible(SensorType type) {
  return type != SensorType::Imu && type != SensorType::Accelerometer && type != SensorType::GtTrajectory;
}

}  // namespace

struct ContainerWriter::Impl {
  std::filesystem::path path;
  std::filesystem::path partial;
  WriterOptions options;
  std::FILE* file = nullptr;
  uint64_t position = 0;
  std::vector<SensorDesc> sensors;
  Metadata metadata;
  std::vector<FrameEntry> index;
  std::vector<int64_t> last_timestamp;
  std::vector<bool> has_frame;
  std::vector<uint8_t> compressed;  // reused across frames
  std::vector<uint8_t> header;      // reused across frames
  bool finished = false;

  [[noreturn]] void fail_io(const char* what) const {
    throw UserError(partial.string() + ": " + what + ": " + std::strerror(errno));
  }
  void write(std::span<const uint8_t> bytes) {
    if (bytes.empty()) return;
    if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) fail_io("write failed");
    position += bytes.size();
  }
  void close_and_remove() {
    if (file) std::fclose(file);
    file = nullptr;
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
  }
};

ContainerWriter::ContainerWriter(const std::filesystem::path& path, WriterOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->partial = path;
  impl_->partial += ".partial";
  impl_->options = options;
  // Validate the level now rather than at the first image.
  std::vector<uint8_t> probe;
  compress(options.compression, options.level, std::span<const uint8_t>(), probe);
  impl_->file = std::fopen(impl_->partial.c_str(), "wb");
  if (!impl_->file) impl_->fail_io("cannot create");
  std::setvbuf(impl_->file, nullptr, _IOFBF, 1 << 20);
  std::vector<uint8_t> header;
  encode_file_header(header);
  impl_->write(header);
}

ContainerWriter::~ContainerWriter() {
  if (impl_ && !impl_->finished) impl_->close_and_remove();
}

uint16_t ContainerWriter::add_sensor(SensorDesc sensor) {
  Impl& w = *impl_;
  if (!w.index.empty()) throw UserError(w.path.string() + ": add_sensor('" + sensor.name + "') after the first frame");
  if (w.sensors.size() >= format::kMaxSensors)
    throw UserError(w.path.string() + ": more than " + std::to_string(format::kMaxSensors) + " sensors");
  if (std::string problem = sensor_problem(sensor); !problem.empty())
    throw UserError(w.path.string() + ": sensor '" + sensor.name + "': " + problem);
  sensor.id = static_cast<uint16_t>(w.sensors.size());
  if (!format::is_camera(sensor.type)) sensor.camera = CameraModel{};  // not stored
  if (sensor.type == SensorType::Accelerometer)
    sensor.imu.gyro_noise_density = sensor.imu.gyro_random_walk = 0;  // no gyroscope: not stored
  else if (sensor.type != SensorType::Imu)
    sensor.imu = ImuNoise{};
  w.sensors.push_back(std::move(sensor));
  w.last_timestamp.push_back(0);
  w.has_frame.push_back(false);
  return w.sensors.back().id;
}

void ContainerWriter::add_frame(uint16_t sensor_id, int64_t timestamp_ns, std::span<const uint8_t> payload) {
  Impl& w = *impl_;
  if (w.finished) throw UserError(w.path.string() + ": add_frame after finish()");
  if (sensor_id >= w.sensors.size())
    throw UserError(w.path.string() + ": add_frame: no sensor with id " + std::to_string(sensor_id));
  const SensorDesc& sensor = w.sensors[sensor_id];
  if (std::string problem = payload_size_problem(sensor, payload.size()); !problem.empty())
    throw UserError(w.path.string() + ": frame at t=" + std::to_string(timestamp_ns) + " ns: " + problem);
  if (w.has_frame[sensor_id] && timestamp_ns <= w.last_timestamp[sensor_id])
    throw UserError(w.path.string() + ": sensor '" + sensor.name + "': timestamp " + std::to_string(timestamp_ns) +
                    " ns is not after the previous one (" + std::to_string(w.last_timestamp[sensor_id]) + " ns)");

  Compression codec = compressible(sensor.type) ? w.options.compression : Compression::None;
  std::span<const uint8_t> stored = payload;
  if (codec != Compression::None) {
    compress(codec, w.options.level, payload, w.compressed);
    const double saved = 1.0 - static_cast<double>(w.compressed.size()) / static_cast<double>(payload.size());
    if (!payload.empty() && saved >= w.options.min_saving && w.compressed.size() < payload.size())
      stored = w.compressed;
    else
      codec = Compression::None;  // (nearly) incompressible: raw reads faster and zero-copy
  }

  const uint32_t payload_crc = crc32(payload);
  const uint32_t stored_crc = codec == Compression::None ? payload_crc : crc32(stored);
  FrameHeader h{sensor_id, codec, timestamp_ns, stored.size(), payload.size(), payload_crc, stored_crc};
  w.header.clear();
  encode_frame_header(h, w.header);
  const uint64_t record_offset = w.position;
  w.write(w.header);
  w.write(stored);
  static constexpr uint8_t kZeros[format::kPayloadAlignment] = {};
  w.write(std::span(kZeros, format::align_up(w.position, format::kPayloadAlignment) - w.position));

  w.index.push_back(FrameEntry{timestamp_ns, sensor_id, codec, record_offset + format::kFrameHeaderSize,
                               stored.size(), payload.size(), payload_crc, stored_crc});
  w.last_timestamp[sensor_id] = timestamp_ns;
  w.has_frame[sensor_id] = true;
}

void ContainerWriter::set_metadata(const std::string& key, const std::string& value) {
  for (auto& [k, v] : impl_->metadata)
    if (k == key) {
      v = value;
      return;
    }
  impl_->metadata.emplace_back(key, value);
}

void ContainerWriter::finish() {
  Impl& w = *impl_;
  if (w.finished) return;
  std::stable_sort(w.index.begin(), w.index.end(), [](const FrameEntry& a, const FrameEntry& b) {
    return a.timestamp_ns != b.timestamp_ns ? a.timestamp_ns < b.timestamp_ns : a.sensor_id < b.sensor_id;
  });

  Trailer t;
  std::vector<uint8_t> table;
  encode_sensor_table(w.sensors, w.metadata, table);
  t.table_offset = w.position;
  t.table_size = table.size();
  t.table_crc = crc32(table);
  w.write(table);

  std::vector<uint8_t> index;
  ByteWriter iw(index);
  iw.u32(format::kIndexTag);
  iw.u32(0);
  iw.u64(w.index.size());
  for (const FrameEntry& e : w.index) encode_index_entry(e, index);
  t.index_offset = w.position;
  t.index_size = index.size();
  t.index_crc = crc32(index);
  w.write(index);

  std::vector<uint8_t> trailer;
  encode_trailer(t, trailer);
  w.write(trailer);

  if (std::fflush(w.file) != 0) w.fail_io("write failed");
  std::FILE* f = w.file;
  w.file = nullptr;
  if (std::fclose(f) != 0) w.fail_io("close failed");
  std::error_code ec;
  std::filesystem::rename(w.partial, w.path, ec);
  if (ec) throw UserError(w.path.string() + ": cannot rename " + w.partial.string() + ": " + ec.message());
  w.finished = true;
}

}  // namespace slamperf::dataset
