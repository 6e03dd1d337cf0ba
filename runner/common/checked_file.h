// Result files written so that a write fault (a full disk, a file-size limit, an I/O error)
// is never silent and never tears what is already there: every write, flush and close is
// checked, the error names the file and the reason (strerror), an appended record is either
// written whole or cut back off, and a replaced file is written aside and renamed over.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace slamperf {

// "cannot write 'out/frames.csv': No space left on device"
std::string write_error_text(const std::filesystem::path& path, int errnum);

// Writes `content` to `path` through `path`.tmp and a rename, so readers see the old file or
// the new one, never half. Throws UserError (write_error_text) and removes the temporary file
// on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// A file of records (CSV rows, trajectory lines) that only ever holds complete records.
class AppendFile {
 public:
  AppendFile() = default;
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  // Opens `path` for writing, emptied (`truncate`) or to go on after its current end.
  // False, with error(), on failure.
  bool open(const std::filesystem::path& path, bool truncate);
  // Writes `record` whole at the end. On a short or failed write the file is cut back to its
  // last complete record; then this and every later call return false and error() says why.
  bool append(std::string_view record);
  // Cuts the file back to `size` bytes (to undo a record whose companion record failed).
  void truncate_to(int64_t size);
  // Closes the file; false, with error(), when the close reports a deferred write error.
  bool close();

  bool is_open() const { return fd_ >= 0; }
  int64_t size() const { return size_; }
  const std::string& error() const { return error_; }

 private:
  void fail(int errnum);

  std::filesystem::path path_;
  int fd_ = -1;
  int64_t size_ = 0;
  std::string error_;
};

}  // namespace slamperf
