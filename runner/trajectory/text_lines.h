// Line-by-line tokenising of trajectory text files with strict number parsing. Every failure
// throws UserError "<file>:<line>: <reason>".
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace slamperf::detail {

// The whole file in memory (trajectory files are small; one read is the fastest path).
// Throws UserError "<file>: cannot open: <reason>" when unreadable.
std::string read_text_file(const std::filesystem::path& path);
// The first whole lines of the file within `max_bytes` (all of it when it is shorter or has no
// line end there): enough to look at its first data line without reading a long file twice.
std::string read_text_head(const std::filesystem::path& path, std::size_t max_bytes);

class TextLines {
 public:
  TextLines(const std::filesystem::path& path, std::string_view text);
  // Next line (without '\n' / "\r\n"); false at the end.
  bool next(std::string_view& line);
  std::size_t line_number() const { return line_number_; }
  // Throws UserError "<file>:<line>: <reason>".
  [[noreturn]] void fail(const std::string& reason) const;

  // Fields separated by any run of the given separator characters.
  void split(std::string_view line, std::string_view separators,
             std::vector<std::string_view>& fields) const;
  // A finite double, the whole field; `what` names the field in the error message.
  double to_double(std::string_view field, const char* what) const;
  int64_t to_int64(std::string_view field, const char* what) const;
  // Decimal seconds ("1305031102.160407", optional sign, optional exponent) to exact ns;
  // digits beyond 1 ns are rounded to nearest.
  int64_t seconds_to_ns(std::string_view field, const char* what) const;

 private:
  std::string file_;
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
};

// True for empty lines, whitespace-only lines and '#' comments.
bool is_blank_or_comment(std::string_view line);

}  // namespace slamperf::detail
