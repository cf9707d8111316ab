// Whole text files (reports, plots, tool outputs); both throw std::runtime_error naming the path on failure.
#pragma once

#include <string>

namespace roadcast::util {

void write_text_file(const std::string& path, const std::string& text);
std::string read_text_file(const std::string& path);

}  // namespace roadcast::util
