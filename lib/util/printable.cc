#include "util/printable.h"

#include <fmt/format.h>

#include "util/utf8.h"

namespace roadcast::util {

std::string printable(std::string_view text, std::size_t max_bytes) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t n = c >= 0x80 ? utf8_sequence_length(text, i) : 1;
    if (i + std::max<std::size_t>(n, 1) > max_bytes) break;
    if (n > 1) {
      out.append(text.substr(i, n));
      i += n;
      continue;
    }
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c >= 0x7f) {
      out += fmt::format("\\x{:02x}", c);
    } else {
      out.push_back(static_cast<char>(c));
    }
    ++i;
  }
  if (i < text.size()) out += fmt::format("...({} bytes)", text.size());
  return out;
}

}  // namespace roadcast::util
