// MCAP's CRC32 (IEEE 802.3, zlib's), over any length: zlib takes at most 4 GiB a call.
#pragma once

#include <algorithm>
#include <cstdint>

#include <zlib.h>

namespace roadcast::mcap {

inline std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::uint64_t size) {
  while (size > 0) {
    const auto n = static_cast<uInt>(std::min<std::uint64_t>(size, std::uint64_t{1} << 30));
    crc = static_cast<std::uint32_t>(::crc32(crc, data, n));
    data += n;
    size -= n;
  }
  return crc;
}

}  // namespace roadcast::mcap
