#include "runner/dataset/frame_record.h"

#include <algorithm>
#include <cstdio>

#include "runner/dataset/crc32.h"
#include "runner/dataset/format.h"

namespace slamperf::dataset {
namespace {

std::string hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

// The last 4 bytes of a record hold the CRC of the bytes before them (after the tag check).
void check_record_crc(ByteReader& in, std::span<const uint8_t> covered, const char* what) {
  const uint64_t at = in.offset();
  uint32_t stored = in.u32();
  uint32_t computed = crc32(covered);
  if (stored != computed)
    in.fail_at(at, std::string(what) + " CRC mismatch (stored " + hex(stored) + ", computed " + hex(computed) +
                       "): the file is corrupt");
}

}  // namespace

void encode_file_header(std::vector<uint8_t>& out) {
  const size_t start = out.size();
  ByteWriter w(out);
  w.bytes(format::kMagic);
  w.u32(format::kFormatVersion);
  w.u32(static_cast<uint32_t>(format::kHeaderSize));
  w.u64(0);  // flags: none defined
  w.u32(0);  // reserved
  w.u32(crc32(std::span(out).subspan(start, 28)));
}

void encode_frame_header(const FrameHeader& h, std::vector<uint8_t>& out) {
  const size_t start = out.size();
  ByteWriter w(out);
  w.u32(format::kFrameTag);
  w.u16(h.sensor_id);
  w.u8(static_cast<uint8_t>(h.compression));
  w.u8(0);
  w.i64(h.timestamp_ns);
  w.u64(h.stored_size);
  w.u64(h.raw_size);
  w.u32(h.payload_crc);
  w.u32(h.stored_crc);
  w.u32(0);  // reserved
  w.u32(crc32(std::span(out).subspan(start, 44)));
}

void encode_index_entry(const FrameEntry& e, std::vector<uint8_t>& out) {
  ByteWriter w(out);
  w.i64(e.timestamp_ns);
  w.u16(e.sensor_id);
  w.u8(static_cast<uint8_t>(e.compression));
  w.u8(0);
  w.u32(e.crc32);
  w.u64(e.offset - format::kFrameHeaderSize);  // the record, not the payload
  w.u64(e.stored_size);
  w.u64(e.raw_size);
  w.u32(e.stored_crc32);
  w.u32(0);  // reserved
}

void encode_trailer(const Trailer& t, std::vector<uint8_t>& out) {
  const size_t start = out.size();
  ByteWriter w(out);
  w.u64(t.table_offset);
  w.u64(t.table_size);
  w.u64(t.index_offset);
  w.u64(t.index_size);
  w.u32(t.table_crc);
  w.u32(t.index_crc);
  w.u32(crc32(std::span(out).subspan(start, 40)));
  w.u32(format::kTrailerTag);
}

uint32_t decode_file_header(ByteReader in) {
  auto magic = in.bytes(format::kMagic.size());
  if (!std::equal(magic.begin(), magic.end(), format::kMagic.begin()))
    in.fail_at(0, "not a slamperf container (magic \\x89SPSEQ\\r\\n missing)");
  const uint32_t version = in.u32();
  const uint32_t header_size = in.u32();
  const uint64_t flags = in.u64();
  in.u32();  // reserved
  // The CRC before the fields: garbage after a valid magic is a corrupt file, and only a header
  // that is intact can really come from a newer slamperf.
  auto covered = std::span<const uint8_t>(magic.data(), 28);
  check_record_crc(in, covered, "file header");
  if (version > format::kFormatVersion)
    in.fail_at(8, "format version " + std::to_string(version) + " is newer than the version " +
                      std::to_string(format::kFormatVersion) + " this build reads; upgrade slamperf");
  if (version == 0) in.fail_at(8, "format version 0 is invalid");
  if (header_size != format::kHeaderSize)
    in.fail_at(12, "header size " + std::to_string(header_size) + ", expected " + std::to_string(format::kHeaderSize));
  if (flags != 0) in.fail_at(16, "unknown header flags " + std::to_string(flags) + " (written by a newer slamperf?)");
  return version;
}

FrameHeader decode_frame_header(ByteReader in) {
  const uint64_t at = in.offset();
  auto covered = in.bytes(44);
  ByteReader fields(covered, at, in.file());
  if (fields.u32() != format::kFrameTag) in.fail_at(at, "frame record tag 'FRAM' missing");
  check_record_crc(in, covered, "frame header");
  FrameHeader h;
  h.sensor_id = fields.u16();
  h.compression = static_cast<Compression>(fields.u8());
  fields.u8();
  h.timestamp_ns = fields.i64();
  h.stored_size = fields.u64();
  h.raw_size = fields.u64();
  h.payload_crc = fields.u32();
  h.stored_crc = fields.u32();
  return h;
}

Trailer decode_trailer(ByteReader in) {
  const uint64_t at = in.offset();
  auto covered = in.bytes(40);
  ByteReader fields(covered, at, in.file());
  Trailer t;
  t.table_offset = fields.u64();
  t.table_size = fields.u64();
  t.index_offset = fields.u64();
  t.index_size = fields.u64();
  t.table_crc = fields.u32();
  t.index_crc = fields.u32();
  const uint64_t crc_at = in.offset();
  const uint32_t stored_crc = in.u32();
  if (in.u32() != format::kTrailerTag)
    in.fail_at(at + 44, "trailer tag 'SQEN' missing (truncated file, or a writer that did not finish)");
  if (stored_crc != crc32(covered))
    in.fail_at(crc_at, "trailer CRC mismatch (stored " + hex(stored_crc) + ", computed " + hex(crc32(covered)) + ")");
  return t;
}

FrameEntry decode_index_entry(ByteReader& in) {
  FrameEntry e;
  e.timestamp_ns = in.i64();
  e.sensor_id = in.u16();
  e.compression = static_cast<Compression>(in.u8());
  in.u8();
  e.crc32 = in.u32();
  e.offset = in.u64();  // record offset for now; the reader checks it and adds the header size
  e.stored_size = in.u64();
  e.raw_size = in.u64();
  e.stored_crc32 = in.u32();
  in.u32();  // reserved
  return e;
}

}  // namespace slamperf::dataset
