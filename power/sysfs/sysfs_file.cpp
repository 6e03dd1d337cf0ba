#include "power/sysfs/sysfs_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

#include "runner/common/error.h"

namespace slamperf::power {

std::optional<std::string> read_attribute(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\0' || s.back() == ' ' || s.back() == '\r'))
    s.pop_back();
  return s;
}

bool parse_number(std::string_view text, double& value) {
  size_t i = 0;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
  const char* first = text.data() + i;
  const char* last = text.data() + text.size();
  auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end == first) return false;
  // What follows must be a separator (newline, space + unit), not more garbage digits/letters.
  return end == last || *end == '\n' || *end == ' ' || *end == '\0';
}

std::optional<double> read_number(const std::filesystem::path& path) {
  auto text = read_attribute(path);
  double v = 0;
  if (!text || !parse_number(*text, v)) return std::nullopt;
  return v;
}

void rewrite_attribute(const std::filesystem::path& path, std::string_view text) {
  int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) return;
  ssize_t ignored = ::write(fd, text.data(), text.size());
  (void)ignored;
  ::close(fd);
}

std::string integer_attribute(double value) {
  return std::to_string(std::llround(std::max(0.0, value))) + "\n";
}

HeldFile::HeldFile(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0)
    throw UserError("cannot open sensor file " + path.string() + ": " + std::strerror(errno));
}

HeldFile::HeldFile(HeldFile&& other) noexcept : fd_(other.fd_), path_(std::move(other.path_)) {
  other.fd_ = -1;
}

HeldFile& HeldFile::operator=(HeldFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    path_ = std::move(other.path_);
    other.fd_ = -1;
  }
  return *this;
}

HeldFile::~HeldFile() {
  if (fd_ >= 0) ::close(fd_);
}

ReadStatus HeldFile::read(double& value) const {
  char buf[64];
  ssize_t n = ::pread(fd_, buf, sizeof buf, 0);
  if (n < 0) return ReadStatus::error;
  struct stat st {};
  if (::fstat(fd_, &st) != 0) return ReadStatus::error;
  if (st.st_nlink == 0) return ReadStatus::vanished;
  if (n == 0) return ReadStatus::garbage;  // being rewritten, or an empty attribute
  return parse_number(std::string_view(buf, static_cast<size_t>(n)), value) ? ReadStatus::ok
                                                                             : ReadStatus::garbage;
}

std::filesystem::path under_root(const std::filesystem::path& root, std::string_view absolute) {
  while (!absolute.empty() && absolute.front() == '/') absolute.remove_prefix(1);
  return root / std::filesystem::path(absolute);
}

}  // namespace slamperf::power
