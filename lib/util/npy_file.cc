#include "util/npy_file.h"

#include <bit>
#include <fstream>
#include <functional>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

namespace roadcast::util {

namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kPreambleBytes = 6 + 2 + 2;  // magic, version, header length
static_assert(std::endian::native == std::endian::little, "the .npy writer writes native floats as '<f4'");

}  // namespace

std::string npy_header(const std::vector<std::size_t>& shape) {
  std::string dims;
  for (std::size_t d : shape) dims += fmt::format("{}, ", d);
  // A one-element tuple keeps its comma; others drop the last one.
  if (shape.size() > 1) dims.resize(dims.size() - 2);
  if (shape.size() == 1) dims.pop_back();
  std::string header = fmt::format("{{'descr': '<f4', 'fortran_order': False, 'shape': ({}), }}", dims);
  const std::size_t padded = (kPreambleBytes + header.size() + 1 + 63) / 64 * 64;
  header.append(padded - kPreambleBytes - header.size() - 1, ' ');
  header += '\n';
  return header;
}

void write_npy_f32(const std::string& path, const std::vector<std::size_t>& shape, const std::vector<float>& data) {
  const std::size_t count = std::accumulate(shape.begin(), shape.end(), std::size_t{1}, std::multiplies<>());
  if (count != data.size()) throw std::invalid_argument(fmt::format("{}: {} values for a shape of {}", path, data.size(), count));
  const std::string header = npy_header(shape);
  if (header.size() > 0xffff) throw std::invalid_argument(path + ": a shape too long for a version 1.0 header");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out.write(kMagic, 6);
  const char version_and_length[4] = {1, 0, static_cast<char>(header.size() & 0xff), static_cast<char>(header.size() >> 8)};
  out.write(version_and_length, 4);
  out << header;
  out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size() * sizeof(float)));
  if (!out.flush()) throw std::runtime_error(path + ": cannot write");
}

}  // namespace roadcast::util
