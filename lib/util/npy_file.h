// Arrays for numpy and PyTorch: NumPy's .npy format, version 1.0, little-endian float32, C order.
// The format is numpy's own (numpy.lib.format), so numpy.load reads the file with no other code.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace roadcast::util {

// Writes data (the product of shape's entries, row-major) as a float32 array of that shape.
// Throws std::invalid_argument when data does not fill the shape, std::runtime_error naming the
// path when the file cannot be written.
void write_npy_f32(const std::string& path, const std::vector<std::size_t>& shape, const std::vector<float>& data);

// The header's text for that shape, padded as the format asks (its length with the preamble a
// multiple of 64, ending in a newline): what write_npy_f32 writes after the magic and length.
std::string npy_header(const std::vector<std::size_t>& shape);

}  // namespace roadcast::util
