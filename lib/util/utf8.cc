#include "util/utf8.h"

namespace roadcast::util {

std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  unsigned int min = 0, code = 0;
  if (c >= 0xc2 && c <= 0xdf) {
    n = 2, min = 0x80, code = c & 0x1fu;
  } else if (c >= 0xe0 && c <= 0xef) {
    n = 3, min = 0x800, code = c & 0x0fu;
  } else if (c >= 0xf0 && c <= 0xf4) {
    n = 4, min = 0x10000, code = c & 0x07u;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xc0u) != 0x80u) return 0;
    code = (code << 6) | (byte(i + k) & 0x3fu);
  }
  if (code < min || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return 0;
  return n;
}

}  // namespace roadcast::util
