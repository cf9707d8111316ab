#include "mcap/chunk_compression.h"

#include <stdexcept>

#ifdef ROADCAST_HAVE_ZSTD
#include <zstd.h>
#endif

namespace roadcast::mcap {
namespace {
// zstd's level 3, its default: about 0.3 GB/s on one core here, far above the topics' rate.
constexpr int kZstdLevel = 3;
}  // namespace

std::string compression_field(Compression c) { return c == Compression::kZstd ? "zstd" : ""; }

bool compression_available(Compression c) {
#ifdef ROADCAST_HAVE_ZSTD
  (void)c;
  return true;
#else
  return c == Compression::kNone;
#endif
}

Compression compression_from_name(const std::string& name) {
  if (name == "none") return Compression::kNone;
  if (name == "zstd") {
    if (!compression_available(Compression::kZstd))
      throw std::invalid_argument("zstd: this build has no libzstd (install libzstd-dev and rebuild)");
    return Compression::kZstd;
  }
  throw std::invalid_argument("unknown compression '" + name + "' (none or zstd)");
}

std::vector<std::uint8_t> zstd_compress(const std::vector<std::uint8_t>& records) {
#ifdef ROADCAST_HAVE_ZSTD
  std::vector<std::uint8_t> out(ZSTD_compressBound(records.size()));
  const std::size_t n = ZSTD_compress(out.data(), out.size(), records.data(), records.size(), kZstdLevel);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
#else
  (void)records;
  throw std::invalid_argument("zstd: this build has no libzstd");
#endif
}

std::vector<std::uint8_t> decompress(const std::string& field, const std::uint8_t* data, std::size_t size,
                                     std::uint64_t uncompressed_size) {
  if (field.empty()) {
    if (size != uncompressed_size) throw std::runtime_error("an uncompressed chunk's size differs from its uncompressed_size");
    return {data, data + size};
  }
#ifdef ROADCAST_HAVE_ZSTD
  if (field == "zstd") {
    std::vector<std::uint8_t> out(uncompressed_size);
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), data, size);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd chunk does not decompress: ") + ZSTD_getErrorName(n));
    if (n != uncompressed_size) throw std::runtime_error("a zstd chunk decompresses to a size other than its uncompressed_size");
    return out;
  }
#endif
  throw std::runtime_error("a chunk compressed with '" + field + "', which this build cannot read");
}

}  // namespace roadcast::mcap
