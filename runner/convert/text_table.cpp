#include "runner/convert/text_table.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

#include "runner/common/error.h"

namespace slamperf::convert {
namespace fs = std::filesystem;

std::string where(const fs::path& file, size_t line) {
  return file.string() + ":" + std::to_string(line);
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

void split_whitespace(std::string_view s, std::vector<std::string>& out) {
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    if (j > i) out.emplace_back(s.substr(i, j - i));
    i = j;
  }
}

void split_comma(std::string_view s, std::vector<std::string>& out) {
  size_t start = 0;
  while (true) {
    size_t comma = s.find(',', start);
    out.emplace_back(trim(s.substr(start, comma == std::string_view::npos ? std::string_view::npos
                                                                          : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

[[noreturn]] void bad_number(std::string_view text, const char* what, const fs::path& file, size_t line) {
  throw UserError(where(file, line) + ": '" + std::string(text) + "' is not " + what);
}

}  // namespace

std::vector<TextRow> read_text_table(const fs::path& file, FieldSeparator separator) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw UserError(file.string() + ": is a directory, not a text file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw UserError(file.string() + ": cannot open file");
  std::vector<TextRow> rows;
  std::string text;
  size_t line = 0;
  while (std::getline(in, text)) {
    ++line;
    std::string_view s = trim(text);
    if (s.empty() || s.front() == '#') continue;
    TextRow row;
    row.line = line;
    if (separator == FieldSeparator::Whitespace)
      split_whitespace(s, row.fields);
    else
      split_comma(s, row.fields);
    rows.push_back(std::move(row));
  }
  if (in.bad()) throw UserError(file.string() + ": read error");
  return rows;
}

void require_fields(const fs::path& file, const TextRow& row, size_t count) {
  if (row.fields.size() < count)
    throw UserError(where(file, row.line) + ": expected at least " + std::to_string(count) +
                    " fields, got " + std::to_string(row.fields.size()));
}

int64_t parse_seconds_to_ns(std::string_view text, const fs::path& file, size_t line) {
  std::string_view s = text;
  bool negative = false;
  if (!s.empty() && (s.front() == '-' || s.front() == '+')) {
    negative = s.front() == '-';
    s.remove_prefix(1);
  }
  size_t dot = s.find('.');
  std::string_view whole = s.substr(0, dot);
  std::string_view frac = dot == std::string_view::npos ? std::string_view{} : s.substr(dot + 1);
  if (whole.empty() && frac.empty()) bad_number(text, "a time in seconds", file, line);
  int64_t seconds = 0;
  for (char c : whole) {
    if (c < '0' || c > '9') bad_number(text, "a time in seconds", file, line);
    if (seconds > (std::numeric_limits<int64_t>::max() / 1'000'000'000 - 9) / 10)
      bad_number(text, "a time in seconds within range", file, line);
    seconds = seconds * 10 + (c - '0');
  }
  int64_t nanos = 0;
  size_t digits = 0;
  bool round_up = false;
  for (char c : frac) {
    if (c < '0' || c > '9') bad_number(text, "a time in seconds", file, line);
    if (digits < 9) {
      nanos = nanos * 10 + (c - '0');
    } else if (digits == 9) {
      round_up = c >= '5';
    }
    ++digits;
  }
  for (size_t d = digits; d < 9; ++d) nanos *= 10;
  int64_t total = seconds * 1'000'000'000 + nanos + (round_up ? 1 : 0);
  return negative ? -total : total;
}

int64_t parse_ns(std::string_view text, const fs::path& file, size_t line) {
  int64_t value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range)
    throw UserError(where(file, line) + ": timestamp '" + std::string(text) +
                    "' is out of range (more than the 19 digits of a 64-bit nanosecond count)");
  if (ec != std::errc() || end != text.data() + text.size())
    bad_number(text, "an integer timestamp in nanoseconds", file, line);
  return value;
}

double parse_double(std::string_view text, const fs::path& file, size_t line) {
  std::string_view s = text;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value))
    bad_number(text, "a finite number", file, line);
  return value;
}

}  // namespace slamperf::convert
