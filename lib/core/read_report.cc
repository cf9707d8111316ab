#include "core/read_report.h"

namespace roadcast::core {

void ReadReport::error(const std::string& file, std::int64_t line, const std::string& what) {
  ++error_count;
  if (errors.size() < kKeptMessages) errors.push_back(file + ":" + std::to_string(line) + ": " + what);
}

ReadReport& ReadReport::operator+=(const ReadReport& other) {
  lines += other.lines;
  error_count += other.error_count;
  for (const auto& e : other.errors) {
    if (errors.size() < kKeptMessages) errors.push_back(e);
  }
  rejected += other.rejected;
  skipped_files.insert(skipped_files.end(), other.skipped_files.begin(), other.skipped_files.end());
  return *this;
}

}  // namespace roadcast::core
