#include "view/json_writer.h"

#include <charconv>
#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "util/utf8.h"

namespace roadcast::view {

void JsonWriter::separate() {
  if (need_comma_) out_.push_back(',');
  need_comma_ = true;
}

JsonWriter& JsonWriter::begin_object() {
  separate();
  out_.push_back('{');
  need_comma_ = false;
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  out_.push_back('}');
  need_comma_ = true;
  return *this;
}

JsonWriter& JsonWriter::begin_array() {
  separate();
  out_.push_back('[');
  need_comma_ = false;
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  out_.push_back(']');
  need_comma_ = true;
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  separate();
  string(name);
  out_.push_back(':');
  need_comma_ = false;
  return *this;
}

JsonWriter& JsonWriter::value(double v) {
  separate();
  if (!std::isfinite(v)) {
    out_ += "null";
  } else {
    char buffer[32];  // the shortest text that reads back as v
    out_.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
  }
  return *this;
}

JsonWriter& JsonWriter::value_mm(double v) {
  if (!(std::abs(v) < 1e15)) return value(v);  // and NaN
  separate();
  // In integer millimetres: integer formatting is several times faster than fixed-point.
  const long long mm = std::llround(v * 1000.0);
  const unsigned long long magnitude = mm < 0 ? 0ULL - static_cast<unsigned long long>(mm) : static_cast<unsigned long long>(mm);
  char buffer[32];
  char* end = buffer;
  if (mm < 0) *end++ = '-';
  end = std::to_chars(end, buffer + sizeof buffer, magnitude / 1000).ptr;
  if (unsigned frac = static_cast<unsigned>(magnitude % 1000); frac != 0) {
    *end++ = '.';
    const char digits[3] = {static_cast<char>('0' + frac / 100), static_cast<char>('0' + frac / 10 % 10),
                            static_cast<char>('0' + frac % 10)};
    int n = 3;
    while (digits[n - 1] == '0') --n;  // 12.500 -> 12.5
    for (int i = 0; i < n; ++i) *end++ = digits[i];
  }
  out_.append(buffer, end);
  return *this;
}

JsonWriter& JsonWriter::value(std::int64_t v) {
  separate();
  char buffer[24];
  out_.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
  return *this;
}

JsonWriter& JsonWriter::value(bool v) {
  separate();
  out_ += v ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view v) {
  separate();
  string(v);
  return *this;
}

void JsonWriter::string(std::string_view s) {
  out_.push_back('"');
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '"' || c == '\\') {
      out_.push_back('\\');
      out_.push_back(static_cast<char>(c));
    } else if (c < 0x20) {
      fmt::format_to(std::back_inserter(out_), "\\u{:04x}", c);
    } else if (c >= 0x80) {
      const std::size_t n = util::utf8_sequence_length(s, i);
      if (n == 0) {
        out_ += "\xef\xbf\xbd";  // U+FFFD for the byte
        ++i;
      } else {
        out_.append(s.substr(i, n));
        i += n;
      }
      continue;
    } else {
      out_.push_back(static_cast<char>(c));
    }
    ++i;
  }
  out_.push_back('"');
}

}  // namespace roadcast::view
