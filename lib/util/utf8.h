// UTF-8 as received: a hostile or broken source's strings need not be UTF-8, and whoever shows
// them (JSON, logs) must tell a well-formed sequence from stray bytes.
#pragma once

#include <cstddef>
#include <string_view>

namespace roadcast::util {

// The length of the well-formed UTF-8 sequence of two to four bytes at s[i], or 0 (an ASCII byte,
// a stray byte, an overlong form, a surrogate, beyond U+10FFFF, or cut short by the end of s).
std::size_t utf8_sequence_length(std::string_view s, std::size_t i);

}  // namespace roadcast::util
