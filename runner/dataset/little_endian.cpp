#include "runner/dataset/little_endian.h"

#include "runner/common/error.h"

namespace slamperf::dataset {

std::string offset_error(const std::string& file, uint64_t offset, const std::string& reason) {
  return file + ": offset " + std::to_string(offset) + ": " + reason;
}

void ByteReader::fail(const std::string& reason) const { fail_at(offset(), reason); }

void ByteReader::fail_at(uint64_t offset, const std::string& reason) const {
  throw UserError(offset_error(file_, offset, reason));
}

void ByteReader::require(uint64_t n) const {
  if (n > data_.size() - pos_)
    fail("need " + std::to_string(n) + " bytes, only " + std::to_string(data_.size() - pos_) +
         " left in this section (truncated or corrupt file)");
}

}  // namespace slamperf::dataset
