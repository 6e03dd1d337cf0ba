#include "runner/common/checked_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "runner/common/error.h"

namespace slamperf {
namespace {

// Writes all of `data` at `offset`; 0, or the errno of the write that failed (ENOSPC when a
// write makes no progress).
int write_all(int fd, std::string_view data, int64_t offset) {
  while (!data.empty()) {
    const ssize_t n = pwrite(fd, data.data(), data.size(), static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return ENOSPC;
    data.remove_prefix(static_cast<size_t>(n));
    offset += n;
  }
  return 0;
}

}  // namespace

std::string write_error_text(const std::filesystem::path& path, int errnum) {
  return "cannot write '" + path.string() + "': " + std::strerror(errnum);
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw UserError(write_error_text(path, errno));
  int err = write_all(fd, content, 0);
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());  // a full disk needs every byte back
    throw UserError(write_error_text(path, err));
  }
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool AppendFile::open(const std::filesystem::path& path, bool truncate) {
  if (fd_ >= 0) close();
  path_ = path;
  error_.clear();
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (truncate ? O_TRUNC : 0), 0644);
  if (fd_ < 0) {
    error_ = write_error_text(path, errno);
    return false;
  }
  struct stat st {};
  size_ = fstat(fd_, &st) == 0 ? static_cast<int64_t>(st.st_size) : 0;
  return true;
}

void AppendFile::fail(int errnum) {
  if (error_.empty()) error_ = write_error_text(path_, errnum);
}

bool AppendFile::append(std::string_view record) {
  if (fd_ < 0 || !error_.empty()) {
    if (error_.empty()) fail(EBADF);
    return false;
  }
  if (const int err = write_all(fd_, record, size_); err != 0) {
    fail(err);
    truncate_to(size_);  // a torn record is cut back off
    return false;
  }
  size_ += static_cast<int64_t>(record.size());
  return true;
}

void AppendFile::truncate_to(int64_t size) {
  if (fd_ < 0) return;
  while (ftruncate(fd_, static_cast<off_t>(size)) != 0 && errno == EINTR) {
  }
  size_ = size;
}

bool AppendFile::close() {
  if (fd_ < 0) return error_.empty();
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0 && errno != EINTR) fail(errno);
  return error_.empty();
}

}  // namespace slamperf
