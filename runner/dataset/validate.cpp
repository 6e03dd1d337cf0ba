// validate(): everything open() cannot afford to do — read every frame record and payload.
// Each check keeps its first problem and a count, so one corrupt byte gives one clear line.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "runner/common/error.h"
#include "runner/dataset/container.h"
#include "runner/dataset/container_internal.h"
#include "runner/dataset/crc32.h"
#include "runner/dataset/format.h"
#include "runner/dataset/frame_record.h"

namespace slamperf::dataset {
namespace {

// Collects the first problem of one check and how many there were.
class CheckResult {
 public:
  explicit CheckResult(std::string name) : name_(std::move(name)) {}
  void problem(const std::string& what) {
    if (count_++ == 0) first_ = what;
  }
  ValidationCheck verdict(const std::string& summary_if_ok) const {
    if (count_ == 0) return {name_, true, summary_if_ok};
    std::string detail = first_;
    if (count_ > 1) detail += " (and " + std::to_string(count_ - 1) + " more)";
    return {name_, false, detail};
  }

 private:
  std::string name_;
  std::string first_;
  size_t count_ = 0;
};

std::string at(const std::string& file, uint64_t offset, const std::string& what) {
  return offset_error(file, offset, what);
}

std::string label(const ContainerAccess::Impl& c, size_t i) {
  const FrameEntry& e = c.entries[i];
  return "frame " + std::to_string(i) + " (sensor '" + c.sensors[e.sensor_id].name + "', t=" +
         std::to_string(e.timestamp_ns) + " ns)";
}

ValidationCheck check_index(const ContainerAccess::Impl& c) {
  CheckResult result("index");
  const std::string& file = c.source.name();
  std::vector<uint8_t> header(format::kFrameHeaderSize);
  for (size_t i = 0; i < c.entries.size(); ++i) {
    const FrameEntry& e = c.entries[i];
    const uint64_t record = e.offset - format::kFrameHeaderSize;
    try {
      c.source.read(record, header);
      FrameHeader h = decode_frame_header(ByteReader(header, record, file));
      if (h.sensor_id != e.sensor_id || h.timestamp_ns != e.timestamp_ns || h.compression != e.compression ||
          h.stored_size != e.stored_size || h.raw_size != e.raw_size || h.payload_crc != e.crc32 ||
          h.stored_crc != e.stored_crc32)
        result.problem(at(file, record, label(c, i) + ": frame header disagrees with the index"));
    } catch (const UserError& error) {
      result.problem(error.what());
    }
  }
  // Records must tile [header, table) in offset order: no overlap, no hidden bytes.
  std::vector<size_t> by_offset(c.entries.size());
  for (size_t i = 0; i < by_offset.size(); ++i) by_offset[i] = i;
  std::sort(by_offset.begin(), by_offset.end(),
            [&](size_t a, size_t b) { return c.entries[a].offset < c.entries[b].offset; });
  uint64_t expected = format::kHeaderSize;
  for (size_t i : by_offset) {
    const FrameEntry& e = c.entries[i];
    const uint64_t record = e.offset - format::kFrameHeaderSize;
    if (record != expected)
      result.problem(at(file, record, label(c, i) + (record < expected ? ": overlaps the previous frame record"
                                                                        : ": unreferenced bytes before this frame record")));
    const uint64_t end = e.offset + e.stored_size;
    expected = format::align_up(end, format::kPayloadAlignment);
    // Padding is zero, so every byte of the file is covered by some check.
    uint8_t padding[format::kPayloadAlignment] = {};
    if (expected > end && expected <= c.data_end) {
      c.source.read(end, std::span(padding, expected - end));
      for (uint64_t k = 0; k < expected - end; ++k)
        if (padding[k] != 0) {
          result.problem(at(file, end + k, label(c, i) + ": non-zero padding after the payload"));
          break;
        }
    }
  }
  if (expected != c.data_end)
    result.problem(at(file, expected, "bytes between the last frame record and the sensor table are not indexed"));
  return result.verdict(std::to_string(c.entries.size()) + " index entries match their frame records");
}

ValidationCheck check_ordering(const ContainerAccess::Impl& c) {
  CheckResult result("ordering");
  const std::string& file = c.source.name();
  for (size_t i = 1; i < c.entries.size(); ++i) {
    const FrameEntry& a = c.entries[i - 1];
    const FrameEntry& b = c.entries[i];
    if (b.timestamp_ns < a.timestamp_ns || (b.timestamp_ns == a.timestamp_ns && b.sensor_id <= a.sensor_id))
      result.problem(at(file, b.offset, label(c, i) + " is not after " + label(c, i - 1) + " in the index"));
  }
  for (const auto& frames : c.per_sensor)
    for (size_t k = 1; k < frames.size(); ++k)
      if (c.entries[frames[k]].timestamp_ns <= c.entries[frames[k - 1]].timestamp_ns)
        result.problem(at(file, c.entries[frames[k]].offset,
                          label(c, frames[k]) + ": timestamp not strictly after the sensor's previous frame"));
  return result.verdict("index sorted by time; timestamps strictly increasing per sensor");
}

}  // namespace

std::vector<ValidationCheck> validate(const Container& container) {
  const ContainerAccess::Impl& c = ContainerAccess::impl(container);
  std::vector<ValidationCheck> checks;
  checks.push_back({"structure", true,
                    "format version " + std::to_string(c.format_version) + ", " + std::to_string(c.sensors.size()) +
                        " sensors, " + std::to_string(c.entries.size()) + " frames; header, trailer, table and index CRCs ok"});
  checks.push_back(check_index(c));
  checks.push_back(check_ordering(c));

  CheckResult sizes("payload-sizes"), crc("crc"), gt("ground-truth");
  std::vector<uint8_t> scratch;
  uint64_t raw_bytes = 0, gt_poses = 0, gt_points = 0;
  for (size_t i = 0; i < c.entries.size(); ++i) {
    const FrameEntry& e = c.entries[i];
    if (e.compression != Compression::None) {
      // CRC of the stored bytes too: some bits (zstd's unused header bit) do not change the output.
      auto stored = c.source.read(e.offset, e.stored_size);
      if (crc32(stored) != e.stored_crc32)
        crc.problem(at(c.source.name(), e.offset, label(c, i) + ": CRC mismatch of the stored (compressed) bytes"));
    }
    std::span<const uint8_t> payload;
    try {
      payload = container.read_unchecked(i, scratch);
    } catch (const UserError& error) {
      sizes.problem(error.what());
      crc.problem(at(c.source.name(), e.offset, label(c, i) + ": not checked, payload does not decode"));
      continue;
    }
    raw_bytes += payload.size();
    if (crc32(payload) != e.crc32) crc.problem(at(c.source.name(), e.offset, label(c, i) + ": CRC mismatch"));
    const SensorType type = c.sensors[e.sensor_id].type;
    if (type == SensorType::GtTrajectory) {
      PoseSample p;
      std::memcpy(&p, payload.data(), sizeof p);
      if (!is_valid_pose(p))
        gt.problem(at(c.source.name(), e.offset, label(c, i) + ": pose not finite or quaternion not unit length"));
      ++gt_poses;
    } else if (type == SensorType::GtPointCloud) {
      const size_t n = payload.size() / sizeof(float);
      for (size_t k = 0; k < n; ++k) {
        float v;
        std::memcpy(&v, payload.data() + k * sizeof v, sizeof v);
        if (!std::isfinite(v)) {
          gt.problem(at(c.source.name(), e.offset + k * sizeof v, label(c, i) + ": point coordinate not finite"));
          break;
        }
      }
      gt_points += n / 3;
    }
  }
  checks.push_back(sizes.verdict("every payload decodes to its sensor's layout (" + std::to_string(raw_bytes) +
                                 " bytes)"));
  checks.push_back(crc.verdict("CRC32 of every payload (stored and decoded) matches"));
  checks.push_back(gt.verdict(gt_poses + gt_points == 0 ? "no ground truth in this file"
                                                        : std::to_string(gt_poses) + " poses with unit quaternions, " +
                                                              std::to_string(gt_points) + " finite points"));
  return checks;
}

}  // namespace slamperf::dataset
