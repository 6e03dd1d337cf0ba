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

}  // namespace slamperf
