// The compressions an MCAP chunk can carry here: none, and zstd when RoadCast was built with
// Debian's libzstd (optional; lz4 is not offered).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace roadcast::mcap {

enum class Compression { kNone, kZstd };

// The chunk's `compression` field: "" or "zstd".
std::string compression_field(Compression c);
// From a flag's or a config's "none" / "zstd"; throws std::invalid_argument for anything else,
// and for zstd in a build without libzstd.
Compression compression_from_name(const std::string& name);
bool compression_available(Compression c);

// A chunk's records compressed with zstd; throws std::invalid_argument in a build without libzstd.
std::vector<std::uint8_t> zstd_compress(const std::vector<std::uint8_t>& records);
// The chunk's records from its field and bytes; throws std::runtime_error when the compression is
// unknown here or the bytes do not decompress to exactly `uncompressed_size`.
std::vector<std::uint8_t> decompress(const std::string& field, const std::uint8_t* data, std::size_t size, std::uint64_t uncompressed_size);

}  // namespace roadcast::mcap
