// Dataset strings (file names from index files, sensor names, metadata) shown to a person:
// control bytes and bytes that are not UTF-8 are escaped, so a crafted name cannot move the
// cursor, clear the screen or break a line of the output.
#pragma once

#include <string>
#include <string_view>

namespace slamperf {

// `text` with each control byte (0x00-0x1f, 0x7f), C1 control (U+0080-U+009F) and byte that
// is not part of valid UTF-8 written as \xNN; everything else unchanged.
std::string printable(std::string_view text);

// True when `text` is valid UTF-8 (no overlong forms, surrogates or values above U+10FFFF).
bool is_valid_utf8(std::string_view text);

// `text` itself when it is valid UTF-8; otherwise each byte that is not part of valid UTF-8
// written as \xNN and each backslash doubled, so the original bytes can be read back from it.
// What result files and `info --json` record for byte strings (paths, -p values, dataset names).
std::string utf8_with_escaped_bytes(std::string_view text);

// The same over every string value and object key of a JSON document (nlohmann::json or
// ordered_json), in place.
template <class Json>
void escape_invalid_utf8(Json& j) {
  if (j.is_string()) {
    auto& s = j.template get_ref<typename Json::string_t&>();
    if (!is_valid_utf8(s)) s = utf8_with_escaped_bytes(s);
  } else if (j.is_array()) {
    for (auto& e : j) escape_invalid_utf8(e);
  } else if (j.is_object()) {
    bool keys_ok = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      keys_ok = keys_ok && is_valid_utf8(it.key());
      escape_invalid_utf8(it.value());
    }
    if (!keys_ok) {
      Json fixed = Json::object();
      for (auto it = j.begin(); it != j.end(); ++it) fixed[utf8_with_escaped_bytes(it.key())] = std::move(it.value());
      j = std::move(fixed);
    }
  }
}

}  // namespace slamperf
