#include "data/line_fields.h"

#include <cmath>

#include <charconv>

namespace roadcast::data {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::string column(std::size_t i) { return "column " + std::to_string(i + 1); }

}  // namespace

LineFields::LineFields(std::string_view line, char delimiter) {
  line = trim(line);
  if (delimiter == ' ') {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      const std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      if (i > start) fields_.push_back(line.substr(start, i - start));
    }
    return;
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(delimiter, start);
    fields_.push_back(trim(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
}

std::string_view LineFields::text(std::size_t i) const {
  if (i >= fields_.size()) throw FieldError(column(i) + " is missing");
  return fields_[i];
}

double LineFields::number(std::size_t i) const {
  const std::string_view t = text(i);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || ptr != t.data() + t.size()) {
    // from_chars rejects "nan"/"inf" spellings some writers use; they are non-finite anyway.
    throw FieldError(column(i) + ": '" + std::string(t) + "' is not a number");
  }
  return v;
}

double LineFields::number_or(std::size_t i, double fallback) const { return text(i).empty() ? fallback : number(i); }

std::int64_t LineFields::integer(std::size_t i) const {
  const std::string_view t = text(i);
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || ptr != t.data() + t.size()) {
    throw FieldError(column(i) + ": '" + std::string(t) + "' is not an integer");
  }
  return v;
}

std::int64_t LineFields::stamp_ns(std::size_t i, std::int64_t ns_per_unit) const {
  const std::int64_t units = integer(i);
  if (units > kMaxRecordingStamp_ns / ns_per_unit || units < -kMaxRecordingStamp_ns / ns_per_unit) {
    throw FieldError(column(i) + ": " + std::to_string(units) + " is beyond the time a recording can span (146 years)");
  }
  return units * ns_per_unit;
}

std::int64_t LineFields::stamp_ns_of_decimal(std::size_t i, double ns_per_unit) const {
  const double ns = number(i) * ns_per_unit;
  if (!(std::abs(ns) < 0x1p62)) {  // rounds to at most kMaxRecordingStamp_ns
    throw FieldError(column(i) + ": '" + std::string(text(i)) + "' is beyond the time a recording can span (146 years)");
  }
  return std::llround(ns);
}

void LineFields::require_at_least(std::size_t n) const {
  if (fields_.size() < n) {
    throw FieldError(std::to_string(fields_.size()) + " fields, expected at least " + std::to_string(n));
  }
}

ColumnIndex::ColumnIndex(const LineFields& header, const std::vector<std::string_view>& required) : width_(header.size()) {
  for (std::size_t i = 0; i < header.size(); ++i) columns_.emplace_back(std::string(header.text(i)), i);
  for (const auto name : required) {
    if (!has(name)) throw FieldError("header has no column '" + std::string(name) + "'");
  }
}

std::size_t ColumnIndex::operator[](std::string_view name) const {
  for (const auto& [n, i] : columns_) {
    if (n == name) return i;
  }
  throw FieldError("no column '" + std::string(name) + "'");
}

bool ColumnIndex::has(std::string_view name) const {
  for (const auto& c : columns_) {
    if (c.first == name) return true;
  }
  return false;
}

}  // namespace roadcast::data
