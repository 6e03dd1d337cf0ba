// Reading sysfs attribute files under an injectable root (a real "/" or a fixture tree).
//
// HeldFile keeps the descriptor open and re-reads it with pread(fd, buf, n, 0), as energymon
// does: no open/close per sample, no allocation on the sampling path.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace slamperf::power {

// Whole file as text, trailing whitespace/NULs removed; nullopt if it cannot be read.
std::optional<std::string> read_attribute(const std::filesystem::path& path);

// First number in a sysfs value such as "1.234567\n", "263808 usec\n" or "0 ms". Returns
// false on anything that does not start with a number (garbage, empty file).
bool parse_number(std::string_view text, double& value);

// Number from a file; nullopt if unreadable or not a number.
std::optional<double> read_number(const std::filesystem::path& path);

// Rewrites a value file in place (truncate and write, never rename: readers hold the inode
// open), as a driver refreshes its attribute. Used by the sensor simulator; errors are ignored.
void rewrite_attribute(const std::filesystem::path& path, std::string_view text);

// A non-negative integer the way sysfs prints one ("1234\n"), rounded; negatives become 0.
std::string integer_attribute(double value);

// vanished: the file was deleted while held (its inode has no link left). sysfs itself fails
// the read of a removed attribute (error), but a plain file keeps answering with its last
// contents, so the link count is what tells.
enum class ReadStatus { ok, garbage, error, vanished };

class HeldFile {
 public:
  HeldFile() = default;
  explicit HeldFile(const std::filesystem::path& path);  // throws UserError if it cannot open
  HeldFile(HeldFile&& other) noexcept;
  HeldFile& operator=(HeldFile&& other) noexcept;
  HeldFile(const HeldFile&) = delete;
  HeldFile& operator=(const HeldFile&) = delete;
  ~HeldFile();

  // pread from offset 0 and parse; `error` when the read itself fails (device gone),
  // `vanished` when the file no longer has a name (fstat: st_nlink == 0).
  ReadStatus read(double& value) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  int fd_ = -1;
  std::filesystem::path path_;
};

// "<root>/<relative>" where relative is written as an absolute sysfs path ("/sys/...").
std::filesystem::path under_root(const std::filesystem::path& root, std::string_view absolute);

}  // namespace slamperf::power
