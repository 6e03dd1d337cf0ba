#include "runner/dataset/file_source.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "runner/common/error.h"
#include "runner/dataset/little_endian.h"

namespace slamperf::dataset {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a directory";
  return "a special file";
}

int open_regular_file(const std::string& path, uint64_t& size) {
  // O_NONBLOCK: opening a FIFO without a writer would otherwise block forever, before fstat
  // could tell what it is. A regular file ignores the flag, and it is cleared again below.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) throw UserError(path + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int error = errno;
    ::close(fd);
    throw UserError(path + ": cannot stat: " + std::strerror(error));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw UserError(path + ": is " + kind_of(st.st_mode) + ", not a regular file");
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  size = static_cast<uint64_t>(st.st_size);
  return fd;
}

}  // namespace

FileSource FileSource::open_stream(const std::string& path) {
  FileSource s;
  s.name_ = path;
  s.fd_ = open_regular_file(path, s.size_);
  ::posix_fadvise(s.fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
  return s;
}

FileSource FileSource::open_mmap(const std::string& path) {
  FileSource s;
  s.name_ = path;
  s.fd_ = open_regular_file(path, s.size_);
  if (s.size_ == 0) return s;  // nothing to map; the reader reports the file as too small
  void* m = ::mmap(nullptr, s.size_, PROT_READ, MAP_PRIVATE, s.fd_, 0);
  if (m == MAP_FAILED) throw UserError(path + ": cannot mmap: " + std::strerror(errno));
  s.map_ = m;
  s.mapped_ = static_cast<const uint8_t*>(m);
  ::close(s.fd_);  // the mapping keeps the file alive
  s.fd_ = -1;
  return s;
}

FileSource FileSource::from_buffer(std::vector<uint8_t> bytes, std::string name) {
  FileSource s;
  s.name_ = std::move(name);
  s.buffer_ = std::move(bytes);
  s.size_ = s.buffer_.size();
  static const uint8_t kEmpty = 0;
  s.mapped_ = s.buffer_.empty() ? &kEmpty : s.buffer_.data();
  return s;
}

FileSource::FileSource(FileSource&& o) noexcept { *this = std::move(o); }

FileSource& FileSource::operator=(FileSource&& o) noexcept {
  if (this != &o) {
    release();
    name_ = std::move(o.name_);
    size_ = o.size_;
    fd_ = o.fd_;
    map_ = o.map_;
    buffer_ = std::move(o.buffer_);  // moving a vector keeps its data pointer
    mapped_ = o.mapped_;
    o.fd_ = -1;
    o.map_ = nullptr;
    o.mapped_ = nullptr;
    o.size_ = 0;
  }
  return *this;
}

FileSource::~FileSource() { release(); }

void FileSource::release() noexcept {
  if (map_) ::munmap(map_, size_);
  if (fd_ >= 0) ::close(fd_);
  map_ = nullptr;
  mapped_ = nullptr;
  fd_ = -1;
}

std::span<const uint8_t> FileSource::view(uint64_t offset, uint64_t length) const {
  if (!mapped_ || !contains(offset, length))
    throw UserError(offset_error(name_, offset, "range of " + std::to_string(length) + " bytes outside the file"));
  // contains() bounded both by the mapped size, which fits size_t (also on 32-bit ARM).
  return {mapped_ + static_cast<size_t>(offset), static_cast<size_t>(length)};
}

void FileSource::read(uint64_t offset, std::span<uint8_t> out) const {
  if (!contains(offset, out.size()))
    throw UserError(offset_error(name_, offset, "range of " + std::to_string(out.size()) + " bytes outside the file"));
  if (mapped_) {
    if (!out.empty()) std::memcpy(out.data(), mapped_ + offset, out.size());
    return;
  }
  size_t done = 0;
  while (done < out.size()) {
    ssize_t n = ::pread(fd_, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw UserError(offset_error(name_, offset + done, std::string("read failed: ") + std::strerror(errno)));
    if (n == 0) throw UserError(offset_error(name_, offset + done, "unexpected end of file (file shrank while open?)"));
    done += static_cast<size_t>(n);
  }
}

std::vector<uint8_t> FileSource::read(uint64_t offset, uint64_t length) const {
  if (!contains(offset, length))
    throw UserError(offset_error(name_, offset, "range of " + std::to_string(length) + " bytes outside the file"));
  std::vector<uint8_t> out(length);
  read(offset, out);
  return out;
}

}  // namespace slamperf::dataset
