#include "core/text_file.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace roadcast::core {

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  if (!(out << text) || !out.flush()) throw std::runtime_error(path + ": cannot write");
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  if (!in || !(text << in.rdbuf())) throw std::runtime_error(path + ": cannot read");
  return text.str();
}

}  // namespace roadcast::core
