// MCAP's serialization (little-endian integers, uint32-length-prefixed strings, maps and arrays)
// into a growing byte buffer, and the framing of a record: opcode, uint64 content length, content.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace roadcast::mcap {

class RecordBuilder {
 public:
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::size_t size() const { return bytes_.size(); }
  bool empty() const { return bytes_.empty(); }
  void clear() { bytes_.clear(); }

  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v) { little_endian(v, 2); }
  void u32(std::uint32_t v) { little_endian(v, 4); }
  void u64(std::uint64_t v) { little_endian(v, 8); }
  void raw(const std::uint8_t* data, std::size_t size) { bytes_.insert(bytes_.end(), data, data + size); }
  void string(const std::string& s);
  void string_map(const std::map<std::string, std::string>& m);
  // Map<uint16, uint64>: channel id to an offset or a count.
  void channel_map(const std::map<std::uint16_t, std::uint64_t>& m);

  // Starts a record of `opcode`; its length is written by end_record, which returns where the
  // record began in bytes().
  void begin_record(std::uint8_t opcode);
  std::size_t end_record();
  // A length prefix (uint32 or uint64) to be filled in by end_prefixed once its bytes are written.
  std::size_t begin_prefixed(int width_bytes);
  void end_prefixed(std::size_t at, int width_bytes);

 private:
  void little_endian(std::uint64_t v, int width_bytes);
  void patch(std::size_t at, std::uint64_t v, int width_bytes);
  std::vector<std::uint8_t> bytes_;
  std::size_t record_start_ = 0;
};

}  // namespace roadcast::mcap
