// Where the reader's bytes come from: a read-only mmap of the file, a pread() stream, or a
// caller-supplied memory buffer (fuzzing, tests). Every access is bounds-checked against the
// size, so a lying index can never make the reader touch bytes outside the file.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace slamperf::dataset {

class FileSource {
 public:
  // Throws UserError "<file>: ..." if the file is missing, not a regular file, or unreadable.
  static FileSource open_mmap(const std::string& path);
  static FileSource open_stream(const std::string& path);
  static FileSource from_buffer(std::vector<uint8_t> bytes, std::string name);

  FileSource(FileSource&& other) noexcept;
  FileSource& operator=(FileSource&& other) noexcept;
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;
  ~FileSource();

  const std::string& name() const { return name_; }
  uint64_t size() const { return size_; }
  bool is_mapped() const { return mapped_ != nullptr; }  // mmap or buffer: view() works

  bool contains(uint64_t offset, uint64_t length) const {
    return offset <= size_ && length <= size_ - offset;
  }
  // Only when is_mapped(); the range must be contained (checked).
  std::span<const uint8_t> view(uint64_t offset, uint64_t length) const;
  // Copies the range into `out` (any mode); throws UserError naming the offset on I/O errors.
  void read(uint64_t offset, std::span<uint8_t> out) const;
  std::vector<uint8_t> read(uint64_t offset, uint64_t length) const;

 private:
  FileSource() = default;
  void release() noexcept;

  std::string name_;
  uint64_t size_ = 0;
  int fd_ = -1;
  void* map_ = nullptr;  // the mmap, if any
  const uint8_t* mapped_ = nullptr;
  std::vector<uint8_t> buffer_;
};

}  // namespace slamperf::dataset
