// The fixed-size records of the container: file header, frame header, index entry, trailer.
// encode_* append exactly the documented bytes; decode_* check tags and CRCs.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "runner/dataset/container.h"
#include "runner/dataset/little_endian.h"

namespace slamperf::dataset {

struct FrameHeader {
  uint16_t sensor_id = 0;
  Compression compression = Compression::None;
  int64_t timestamp_ns = 0;
  uint64_t stored_size = 0;
  uint64_t raw_size = 0;
  uint32_t payload_crc = 0;  // of the raw (decoded) payload, as in the index
  uint32_t stored_crc = 0;   // of the stored bytes: catches flips a decoder would ignore
};

struct Trailer {
  uint64_t table_offset = 0, table_size = 0;
  uint64_t index_offset = 0, index_size = 0;
  uint32_t table_crc = 0, index_crc = 0;
};

void encode_file_header(std::vector<uint8_t>& out);
void encode_frame_header(const FrameHeader& h, std::vector<uint8_t>& out);
void encode_index_entry(const FrameEntry& e, std::vector<uint8_t>& out);  // e.offset = payload offset
void encode_trailer(const Trailer& t, std::vector<uint8_t>& out);

// `in` spans exactly the record. Throw UserError naming the file and offset.
uint32_t decode_file_header(ByteReader in);  // returns the format version (checked)
FrameHeader decode_frame_header(ByteReader in);
Trailer decode_trailer(ByteReader in);
// Index entries are not CRC'd one by one (the index section has one CRC); raw fields only.
FrameEntry decode_index_entry(ByteReader& in);

}  // namespace slamperf::dataset
