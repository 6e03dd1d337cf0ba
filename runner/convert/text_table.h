// Line-oriented text tables (TUM lists, EuRoC csv, ICL-NUIM associations) and exact number
// parsing. Every error names the file and the 1-based line.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace slamperf::convert {

struct TextRow {
  size_t line = 0;  // 1-based line number in the file
  std::vector<std::string> fields;
};

enum class FieldSeparator { Whitespace, Comma };

// Reads every non-empty line that does not start with '#'. Comma rows also accept spaces
// around fields; '\r' line endings are accepted. Throws UserError if the file is unreadable.
std::vector<TextRow> read_text_table(const std::filesystem::path& file, FieldSeparator separator);

// "file:line" for messages.
std::string where(const std::filesystem::path& file, size_t line);

// Throws UserError "file:line: expected at least N fields, got M".
void require_fields(const std::filesystem::path& file, const TextRow& row, size_t count);

// Decimal seconds ("1305031102.175304", "12", "-0.5") to integer nanoseconds, exactly for up to
// 9 fractional digits (more are rounded half-up). Throws UserError naming file:line.
int64_t parse_seconds_to_ns(std::string_view text, const std::filesystem::path& file, size_t line);
// An integer nanosecond timestamp ("1403715273262142976").
int64_t parse_ns(std::string_view text, const std::filesystem::path& file, size_t line);
// A finite double (from_chars, locale independent).
double parse_double(std::string_view text, const std::filesystem::path& file, size_t line);

}  // namespace slamperf::convert
