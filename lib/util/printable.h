// A received string as a log line may show it: a source id or a detail can be megabytes long and
// hold control bytes (a forged log line, a terminal's escape sequences). The head only, every
// control byte, backslash and stray non-UTF-8 byte escaped (\n, \t, \\, \xNN), well-formed UTF-8
// kept, and how long the whole was when it was cut.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace roadcast::util {

// At most max_bytes of `text` (never splitting a UTF-8 sequence), escaped; a cut one ends in
// "...(N bytes)".
std::string printable(std::string_view text, std::size_t max_bytes = 64);

}  // namespace roadcast::util
