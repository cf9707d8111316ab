#include "util/text_file.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace roadcast::util {

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  if (!(out << text) || !out.flush()) throw std::runtime_error(path + ": cannot write");
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  // Not `text << in.rdbuf()`: it fails on an empty file, which is a file of no text.
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw std::runtime_error(path + ": cannot read");
  return text;
}

}  // namespace roadcast::util
