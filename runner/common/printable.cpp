#include "runner/common/printable.h"

#include <cstdint>

namespace slamperf {
namespace {

// Length of the valid UTF-8 sequence starting at text[i], 0 if none starts there.
size_t utf8_sequence_length(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<uint8_t>(text[k]); };
  const uint8_t b0 = byte(i);
  if (b0 < 0x80) return 1;
  size_t length = 0;
  uint32_t min = 0, code = 0;
  if ((b0 & 0xe0) == 0xc0) length = 2, min = 0x80, code = b0 & 0x1fu;
  else if ((b0 & 0xf0) == 0xe0) length = 3, min = 0x800, code = b0 & 0x0fu;
  else if ((b0 & 0xf8) == 0xf0) length = 4, min = 0x10000, code = b0 & 0x07u;
  else return 0;
  if (i + length > text.size()) return 0;
  for (size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xc0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3fu);
  }
  if (code < min || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return 0;
  return length;
}

void append_hex(std::string& out, uint8_t b) {
  static const char digits[] = "0123456789abcdef";
  out += "\\x";
  out += digits[b >> 4];
  out += digits[b & 0xf];
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const auto b = static_cast<uint8_t>(text[i]);
    const size_t n = utf8_sequence_length(text, i);
    const bool c1 = n == 2 && b == 0xc2 && static_cast<uint8_t>(text[i + 1]) < 0xa0;
    if (n == 0 || b < 0x20 || b == 0x7f) {
      append_hex(out, b);
      ++i;
    } else if (c1) {
      append_hex(out, b);
      append_hex(out, static_cast<uint8_t>(text[i + 1]));
      i += 2;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

std::string utf8_with_escaped_bytes(std::string_view text) {
  if (is_valid_utf8(text)) return std::string(text);
  std::string out;
  out.reserve(text.size() + 8);
  for (size_t i = 0; i < text.size();) {
    const size_t n = utf8_sequence_length(text, i);
    if (n == 0) {
      append_hex(out, static_cast<uint8_t>(text[i]));
      ++i;
    } else {
      if (text[i] == '\\') out += '\\';  // doubled, so every \xNN in the result is an escape
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

bool is_valid_utf8(std::string_view text) {
  for (size_t i = 0; i < text.size();) {
    const size_t n = utf8_sequence_length(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

}  // namespace slamperf
