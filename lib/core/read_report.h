// What reading input (a dataset, a recording) found: malformed lines (skipped, with file and line) and refused agents.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/rejection.h"

namespace roadcast::core {

struct ReadReport {
  static constexpr std::size_t kKeptMessages = 50;

  std::int64_t lines = 0;           // data lines read (header and blank lines not counted)
  std::int64_t error_count = 0;     // malformed lines and refused agents, all counted
  std::vector<std::string> errors;  // the first kKeptMessages, as "file:line: what"
  RejectionCounts rejected;
  std::vector<std::string> skipped_files;  // in a folder: files of no supported format

  void error(const std::string& file, std::int64_t line, const std::string& what);
  ReadReport& operator+=(const ReadReport& other);
};

}  // namespace roadcast::core
