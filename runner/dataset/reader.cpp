// Container: opens and checks header, trailer, sensor table and index (O(index), no frame is
// read), then serves frames by index from an mmap (zero-copy when uncompressed) or by pread.
#include <algorithm>
#include <bit>
#include <cstring>

#include "runner/common/error.h"
#include "runner/dataset/codec.h"
#include "runner/dataset/container.h"
#include "runner/dataset/container_internal.h"
#include "runner/dataset/crc32.h"
#include "runner/dataset/format.h"
#include "runner/dataset/frame_record.h"
#include "runner/dataset/payload_layout.h"
#include "runner/dataset/sensor_table.h"

namespace slamperf::dataset {

static_assert(std::endian::native == std::endian::little,
              "frame payloads are little-endian and served zero-copy; a big-endian host needs byte swapping");

namespace {

std::string frame_label(const ContainerAccess::Impl& c, size_t i) {
  const FrameEntry& e = c.entries[i];
  return "frame " + std::to_string(i) + " (sensor '" + c.sensors[e.sensor_id].name + "', t=" +
         std::to_string(e.timestamp_ns) + " ns)";
}

// Upper bound of what a codec can expand `stored` bytes to (LZ4: < 255x; zstd: a 4-byte RLE
// block yields at most 128 KiB). Stops a forged index from asking for huge buffers.
uint64_t max_decoded_size(Compression codec, uint64_t stored) {
  const uint64_t factor = codec == Compression::Lz4 ? 256 : 32768;
  return stored > kMaxFrameBytes ? kMaxFrameBytes : stored * factor + 1024;
}

void parse(ContainerAccess::Impl& c) {
  const FileSource& src = c.source;
  const std::string& file = src.name();
  const uint64_t minimum = format::kHeaderSize + format::kTrailerSize;
  if (src.size() < format::kMagic.size()) {
    // Too short to even hold the magic: say so plainly rather than "not a container".
    throw UserError(offset_error(file, 0, "file is " + std::to_string(src.size()) +
                                              " bytes, too small for a slamperf container"));
  }
  {
    auto header = src.read(0, std::min<uint64_t>(format::kHeaderSize, src.size()));
    ByteReader in(header, 0, file);
    // Check the magic before the size, so a random file is called what it is.
    if (!std::equal(format::kMagic.begin(), format::kMagic.end(), header.begin()))
      in.fail_at(0, "not a slamperf container (magic \\x89SPSEQ\\r\\n missing)");
    if (src.size() < minimum)
      in.fail_at(src.size(), "file is " + std::to_string(src.size()) + " bytes, smaller than header + trailer (" +
                                 std::to_string(minimum) + " bytes): truncated");
    c.format_version = decode_file_header(in);
  }

  const uint64_t trailer_at = src.size() - format::kTrailerSize;
  auto trailer_bytes = src.read(trailer_at, format::kTrailerSize);
  const Trailer t = decode_trailer(ByteReader(trailer_bytes, trailer_at, file));

  // Layout: header | frame records | table | index | trailer, back to back.
  if (t.index_offset > trailer_at || t.index_size != trailer_at - t.index_offset)
    throw UserError(offset_error(file, trailer_at + 16, "index offset/size do not end at the trailer"));
  if (t.table_offset < format::kHeaderSize || t.table_offset > t.index_offset ||
      t.table_size != t.index_offset - t.table_offset)
    throw UserError(offset_error(file, trailer_at, "sensor table offset/size do not end at the index"));
  c.data_end = t.table_offset;

  auto table = src.read(t.table_offset, t.table_size);
  if (crc32(table) != t.table_crc) throw UserError(offset_error(file, t.table_offset, "sensor table CRC mismatch"));
  ByteReader table_in(table, t.table_offset, file);
  decode_sensor_table(table_in, c.sensors, c.metadata);

  auto index = src.read(t.index_offset, t.index_size);
  if (crc32(index) != t.index_crc) throw UserError(offset_error(file, t.index_offset, "index CRC mismatch"));
  ByteReader in(index, t.index_offset, file);
  if (in.u32() != format::kIndexTag) in.fail_at(t.index_offset, "index tag 'INDX' missing");
  in.u32();  // reserved
  const uint64_t count = in.u64();
  if (count > (t.index_size - format::kIndexHeaderSize) / format::kIndexEntrySize ||
      t.index_size != format::kIndexHeaderSize + count * format::kIndexEntrySize)
    in.fail_at(t.index_offset + 8, "index claims " + std::to_string(count) + " frames, but the section holds " +
                                        std::to_string((t.index_size - format::kIndexHeaderSize) / format::kIndexEntrySize));
  if (count > UINT32_MAX) in.fail_at(t.index_offset + 8, "more than 2^32 frames");

  c.entries.reserve(count);  // bounded by the section size checked above
  c.per_sensor.assign(c.sensors.size(), {});
  for (uint64_t i = 0; i < count; ++i) {
    const uint64_t at = in.offset();
    FrameEntry e = decode_index_entry(in);
    const std::string which = "index entry " + std::to_string(i);
    if (e.sensor_id >= c.sensors.size())
      in.fail_at(at + 8, which + ": sensor id " + std::to_string(e.sensor_id) + " but only " +
                             std::to_string(c.sensors.size()) + " sensors");
    if (static_cast<uint8_t>(e.compression) > static_cast<uint8_t>(Compression::Zstd))
      in.fail_at(at + 10, which + ": unknown compression " + std::to_string(static_cast<int>(e.compression)));
    const uint64_t record = e.offset;
    if (record < format::kHeaderSize || record % format::kPayloadAlignment != 0 || record > c.data_end ||
        c.data_end - record < format::kFrameHeaderSize ||
        e.stored_size > c.data_end - record - format::kFrameHeaderSize)
      in.fail_at(at + 16, which + ": frame record at " + std::to_string(record) + " (" +
                              std::to_string(e.stored_size) + " bytes) lies outside the frame data [" +
                              std::to_string(format::kHeaderSize) + ", " + std::to_string(c.data_end) + ")");
    if (e.compression == Compression::None && e.stored_size != e.raw_size)
      in.fail_at(at + 24, which + ": uncompressed frame with stored size " + std::to_string(e.stored_size) +
                              " != raw size " + std::to_string(e.raw_size));
    if (e.compression == Compression::None && e.stored_crc32 != e.crc32)
      in.fail_at(at + 40, which + ": uncompressed frame with two different CRCs");
    if (e.compression != Compression::None && e.raw_size > max_decoded_size(e.compression, e.stored_size))
      in.fail_at(at + 32, which + ": raw size " + std::to_string(e.raw_size) + " cannot come from " +
                              std::to_string(e.stored_size) + " bytes of " + to_string(e.compression));
    if (e.raw_size > kMaxFrameBytes)
      in.fail_at(at + 32, which + ": raw size " + std::to_string(e.raw_size) + " exceeds the limit of " +
                              std::to_string(kMaxFrameBytes) + " bytes");
    if (std::string problem = payload_size_problem(c.sensors[e.sensor_id], e.raw_size); !problem.empty())
      in.fail_at(at + 32, which + ": " + problem);
    e.offset = record + format::kFrameHeaderSize;
    c.per_sensor[e.sensor_id].push_back(static_cast<uint32_t>(i));
    c.entries.push_back(e);
  }
}

}  // namespace

Container::Container(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Container::Container(Container&&) noexcept = default;
Container& Container::operator=(Container&&) noexcept = default;
Container::~Container() = default;

Container Container::open(const std::filesystem::path& path, ReadMode mode) {
  auto source = mode == ReadMode::Mmap ? FileSource::open_mmap(path.string()) : FileSource::open_stream(path.string());
  auto impl = std::make_unique<Impl>(std::move(source));
  impl->path = path;
  impl->mode = mode;
  parse(*impl);
  return Container(std::move(impl));
}

Container Container::open_buffer(std::vector<uint8_t> bytes, const std::string& name) {
  auto impl = std::make_unique<Impl>(FileSource::from_buffer(std::move(bytes), name));
  impl->path = name;
  impl->mode = ReadMode::Mmap;
  parse(*impl);
  return Container(std::move(impl));
}

bool Container::is_container(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  uint8_t magic[format::kMagic.size()] = {};
  const size_t n = std::fread(magic, 1, sizeof magic, f);
  std::fclose(f);
  return n == sizeof magic && std::equal(format::kMagic.begin(), format::kMagic.end(), magic);
}

const std::filesystem::path& Container::path() const { return impl_->path; }
uint32_t Container::format_version() const { return impl_->format_version; }
uint64_t Container::file_size() const { return impl_->source.size(); }
ReadMode Container::mode() const { return impl_->mode; }
const std::vector<SensorDesc>& Container::sensors() const { return impl_->sensors; }
const std::vector<std::pair<std::string, std::string>>& Container::metadata() const { return impl_->metadata; }
size_t Container::frame_count() const { return impl_->entries.size(); }

const SensorDesc* Container::find_sensor(SensorType type, size_t nth) const {
  for (const SensorDesc& s : impl_->sensors)
    if (s.type == type && nth-- == 0) return &s;
  return nullptr;
}

const FrameEntry& Container::frame(size_t index) const {
  SLAMPERF_CHECK(index < impl_->entries.size());
  return impl_->entries[index];
}

std::span<const uint32_t> Container::frames_of(uint16_t sensor_id) const {
  if (sensor_id >= impl_->per_sensor.size()) return {};
  return impl_->per_sensor[sensor_id];
}

namespace {

[[noreturn]] void crc_mismatch(const ContainerAccess::Impl& c, size_t index, uint32_t expected, uint32_t computed) {
  char detail[80];
  std::snprintf(detail, sizeof detail, ": CRC mismatch (index 0x%08x, stored bytes 0x%08x)", expected, computed);
  throw UserError(offset_error(c.source.name(), c.entries[index].offset, frame_label(c, index) + detail));
}

[[noreturn]] void corrupt(const ContainerAccess::Impl& c, size_t index) {
  const FrameEntry& e = c.entries[index];
  throw UserError(offset_error(c.source.name(), e.offset,
                               frame_label(c, index) + ": corrupt " + to_string(e.compression) + " payload"));
}

// The one read path: stored bytes from the map or by pread, CRC of the stored bytes if
// `check`, then decoding into `scratch` (compressed frames only).
std::span<const uint8_t> read_payload(const ContainerAccess::Impl& c, size_t index, std::vector<uint8_t>& scratch,
                                      bool check) {
  const FrameEntry& e = c.entries[index];
  const FileSource& src = c.source;
  const auto raw_size = static_cast<size_t>(e.raw_size);
  const auto stored_size = static_cast<size_t>(e.stored_size);
  std::span<const uint8_t> stored;
  if (src.is_mapped()) {
    stored = src.view(e.offset, stored_size);
    if (check && crc32(stored) != e.stored_crc32) crc_mismatch(c, index, e.stored_crc32, crc32(stored));
    if (e.compression == Compression::None) return stored;  // zero-copy
    scratch.resize(raw_size);
  } else {
    // Stored bytes go behind the decoded ones in the same buffer: no second allocation.
    const size_t behind = e.compression == Compression::None ? 0 : raw_size;
    scratch.resize(behind + stored_size);
    src.read(e.offset, std::span(scratch.data() + behind, stored_size));
    stored = std::span(scratch.data() + behind, stored_size);
    if (check && crc32(stored) != e.stored_crc32) crc_mismatch(c, index, e.stored_crc32, crc32(stored));
    if (e.compression == Compression::None) return stored;
  }
  if (!decompress(e.compression, stored, std::span(scratch.data(), raw_size))) corrupt(c, index);
  return {scratch.data(), raw_size};
}

}  // namespace

std::span<const uint8_t> Container::read_unchecked(size_t index, std::vector<uint8_t>& scratch) const {
  SLAMPERF_CHECK(index < impl_->entries.size());
  return read_payload(*impl_, index, scratch, false);
}

std::span<const uint8_t> Container::read(size_t index, std::vector<uint8_t>& scratch) const {
  SLAMPERF_CHECK(index < impl_->entries.size());
  return read_payload(*impl_, index, scratch, true);
}

std::vector<std::pair<int64_t, PoseSample>> Container::ground_truth() const {
  std::vector<std::pair<int64_t, PoseSample>> out;
  const SensorDesc* gt = find_sensor(SensorType::GtTrajectory);
  if (!gt) return out;
  std::vector<uint8_t> scratch;
  for (uint32_t i : frames_of(gt->id)) {
    auto payload = read(i, scratch);
    PoseSample pose;
    std::memcpy(&pose, payload.data(), sizeof pose);  // size checked on open
    // Refused here, not only by validate: export-gt and run would pass the NaN on silently.
    if (!is_valid_pose(pose))
      throw UserError(offset_error(impl_->source.name(), impl_->entries[i].offset,
                                   "ground-truth " + frame_label(*impl_, i) +
                                       ": pose not finite or quaternion not unit length"));
    out.emplace_back(impl_->entries[i].timestamp_ns, pose);
  }
  return out;
}

std::vector<float> Container::ground_truth_points() const {
  std::vector<float> xyz;
  const SensorDesc* gt = find_sensor(SensorType::GtPointCloud);
  if (!gt) return xyz;
  std::vector<uint8_t> scratch;
  for (uint32_t i : frames_of(gt->id)) {  // one frame by convention; every one is taken
    auto payload = read(i, scratch);       // a multiple of 12 bytes, checked on open
    const size_t old = xyz.size();
    xyz.resize(old + payload.size() / sizeof(float));
    if (!payload.empty()) std::memcpy(xyz.data() + old, payload.data(), payload.size());
  }
  return xyz;
}

}  // namespace slamperf::dataset
