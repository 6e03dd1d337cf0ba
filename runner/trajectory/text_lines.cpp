#include "runner/trajectory/text_lines.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "runner/common/error.h"

namespace slamperf::detail {

std::string read_text_file(const std::filesystem::path& path) {
  std::error_code is_dir;
  if (std::filesystem::is_directory(path, is_dir))
    throw UserError(path.string() + ": is a directory, not a trajectory file");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    const char* why = std::filesystem::exists(path, ec) ? "permission denied or not a file"
                                                        : "no such file";
    throw UserError(path.string() + ": cannot open: " + why);
  }
  // One read of the known size: growing a stream buffer copied and page-faulted a KITTI
  // sequence's text several times over, the largest cost of `slamperf eval` after start-up.
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) {
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (in.bad() || static_cast<std::uintmax_t>(in.gcount()) != size) throw UserError(path.string() + ": read error");
    return text;
  }
  std::ostringstream buffer;  // not a regular file (a pipe): its size is not known
  buffer << in.rdbuf();
  if (in.bad()) throw UserError(path.string() + ": read error");
  return std::move(buffer).str();
}

std::string read_text_head(const std::filesystem::path& path, std::size_t max_bytes) {
  std::error_code is_dir;
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, is_dir)) return read_text_file(path);  // which names the reason
  std::string head(max_bytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(max_bytes));
  if (in.bad()) throw UserError(path.string() + ": read error");
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got < max_bytes) {
    head.resize(got);
    return head;
  }
  const std::size_t last_line_end = head.rfind('\n');
  if (last_line_end == std::string::npos) return read_text_file(path);
  head.resize(last_line_end + 1);
  return head;
}

TextLines::TextLines(const std::filesystem::path& path, std::string_view text)
    : file_(path.string()), text_(text) {}

bool TextLines::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', pos_);
  if (end == std::string_view::npos) end = text_.size();
  line = text_.substr(pos_, end - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = end + 1;
  ++line_number_;
  return true;
}

void TextLines::fail(const std::string& reason) const {
  throw UserError(file_ + ":" + std::to_string(line_number_) + ": " + reason);
}

void TextLines::split(std::string_view line, std::string_view separators,
                      std::vector<std::string_view>& fields) const {
  fields.clear();
  // A plain loop over the two or three separators: string_view::find calls memchr per character.
  const auto is_separator = [separators](char c) {
    for (char s : separators)
      if (c == s) return true;
    return false;
  };
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_separator(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !is_separator(line[j])) ++j;
    fields.push_back(line.substr(i, j - i));
    i = j;
  }
}

double TextLines::to_double(std::string_view field, const char* what) const {
  double value = 0;
  const char* begin = field.data();
  const char* end = begin + field.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars rejects a leading '+'
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) fail(std::string(what) + " '" + std::string(field) + "' is out of range");
  if (ec != std::errc() || ptr != end)
    fail(std::string(what) + " '" + std::string(field) + "' is not a number");
  if (!std::isfinite(value)) fail(std::string(what) + " is " + std::string(field) + " (not finite)");
  return value;
}

int64_t TextLines::to_int64(std::string_view field, const char* what) const {
  int64_t value = 0;
  const char* begin = field.data();
  const char* end = begin + field.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) fail(std::string(what) + " '" + std::string(field) + "' is out of range");
  if (ec != std::errc() || ptr != end)
    fail(std::string(what) + " '" + std::string(field) + "' is not an integer");
  return value;
}

int64_t TextLines::seconds_to_ns(std::string_view field, const char* what) const {
  // Exact path for plain decimals: integer digits and up to 9 fraction digits are integers.
  std::size_t i = 0;
  bool negative = false;
  if (i < field.size() && (field[i] == '-' || field[i] == '+')) negative = field[i++] == '-';
  const std::size_t int_begin = i;
  while (i < field.size() && field[i] >= '0' && field[i] <= '9') ++i;
  const std::size_t int_end = i;
  std::size_t frac_begin = i, frac_end = i;
  if (i < field.size() && field[i] == '.') {
    frac_begin = ++i;
    while (i < field.size() && field[i] >= '0' && field[i] <= '9') ++i;
    frac_end = i;
  }
  const bool has_digits = int_end > int_begin || frac_end > frac_begin;
  if (i == field.size() && has_digits && int_end - int_begin <= 10) {
    int64_t seconds = 0;
    for (std::size_t k = int_begin; k < int_end; ++k) seconds = seconds * 10 + (field[k] - '0');
    // Ten digits reach 9999999999 s, past int64 nanoseconds (about 9223372036 s).
    if (seconds >= 9'223'372'036) fail(std::string(what) + " '" + std::string(field) + "' is out of range");
    int64_t frac_ns = 0;
    std::size_t digits = 0;
    for (std::size_t k = frac_begin; k < frac_end && digits < 9; ++k, ++digits)
      frac_ns = frac_ns * 10 + (field[k] - '0');
    for (; digits < 9; ++digits) frac_ns *= 10;
    // Round on the 10th fraction digit (the rest only matter for an exact tie, ignored).
    if (frac_end - frac_begin > 9 && field[frac_begin + 9] >= '5') ++frac_ns;
    const int64_t ns = seconds * 1'000'000'000 + frac_ns;
    return negative ? -ns : ns;
  }
  // Exponent notation or very large values: through long double (64-bit mantissa).
  const double seconds = to_double(field, what);
  const long double ns = static_cast<long double>(seconds) * 1e9L;
  if (std::fabs(ns) > 9.2e18L) fail(std::string(what) + " '" + std::string(field) + "' is out of range");
  return static_cast<int64_t>(std::llround(ns));
}

bool is_blank_or_comment(std::string_view line) {
  for (char c : line) {
    if (c == '#') return true;
    if (c != ' ' && c != '\t' && c != '\r') return false;
  }
  return true;
}

}  // namespace slamperf::detail
