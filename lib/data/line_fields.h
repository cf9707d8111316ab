// One line of a text dataset split into fields, with typed access whose errors say which column
// and what was wrong.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/rejection.h"

namespace roadcast::data {

// A malformed field. With a reason, the row is a valid line describing an agent RoadCast refuses
// (an unknown class, say) and is counted under that reason.
class FieldError : public std::runtime_error {
 public:
  explicit FieldError(const std::string& what, std::optional<core::RejectReason> reason = std::nullopt)
      : std::runtime_error(what), reason_(reason) {}
  std::optional<core::RejectReason> reason() const { return reason_; }

 private:
  std::optional<core::RejectReason> reason_;
};

// Stamps a recording may carry: within ±(2^62 - 1) ns (146 years) of its epoch, so that the
// difference of any two of them fits in int64. A field beyond is a malformed line.
inline constexpr std::int64_t kMaxRecordingStamp_ns = (std::int64_t{1} << 62) - 1;

class LineFields {
 public:
  // delimiter ' ' splits on runs of blanks and tabs; any other character splits on that character.
  LineFields(std::string_view line, char delimiter);

  std::size_t size() const { return fields_.size(); }
  std::string_view text(std::size_t i) const;
  double number(std::size_t i) const;
  // An empty field reads as `fallback`; otherwise as number().
  double number_or(std::size_t i, double fallback) const;
  std::int64_t integer(std::size_t i) const;
  // A time in ns from a field counting units of `ns_per_unit` ns: an integer count, or (the
  // second) a decimal one, rounded to the ns. Beyond kMaxRecordingStamp_ns: FieldError.
  std::int64_t stamp_ns(std::size_t i, std::int64_t ns_per_unit) const;
  std::int64_t stamp_ns_of_decimal(std::size_t i, double ns_per_unit) const;
  void require_at_least(std::size_t n) const;

 private:
  std::vector<std::string_view> fields_;
};

// Column positions by header name, for CSV formats whose columns are named.
class ColumnIndex {
 public:
  ColumnIndex() = default;
  // Throws FieldError naming the first required column the header lacks.
  ColumnIndex(const LineFields& header, const std::vector<std::string_view>& required);
  std::size_t operator[](std::string_view name) const;
  bool has(std::string_view name) const;
  std::size_t width() const { return width_; }

 private:
  std::vector<std::pair<std::string, std::size_t>> columns_;
  std::size_t width_ = 0;
};

}  // namespace roadcast::data
