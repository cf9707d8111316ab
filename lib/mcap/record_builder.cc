#include "mcap/record_builder.h"

#include <stdexcept>

namespace roadcast::mcap {

void RecordBuilder::little_endian(std::uint64_t v, int width_bytes) {
  for (int i = 0; i < width_bytes; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void RecordBuilder::patch(std::size_t at, std::uint64_t v, int width_bytes) {
  for (int i = 0; i < width_bytes; ++i) bytes_[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
}

void RecordBuilder::string(const std::string& s) {
  u32(static_cast<std::uint32_t>(s.size()));
  raw(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
}

void RecordBuilder::string_map(const std::map<std::string, std::string>& m) {
  const std::size_t at = begin_prefixed(4);
  for (const auto& [key, value] : m) {
    string(key);
    string(value);
  }
  end_prefixed(at, 4);
}

void RecordBuilder::channel_map(const std::map<std::uint16_t, std::uint64_t>& m) {
  const std::size_t at = begin_prefixed(4);
  for (const auto& [channel, value] : m) {
    u16(channel);
    u64(value);
  }
  end_prefixed(at, 4);
}

void RecordBuilder::begin_record(std::uint8_t opcode) {
  record_start_ = bytes_.size();
  u8(opcode);
  u64(0);
}

std::size_t RecordBuilder::end_record() {
  patch(record_start_ + 1, bytes_.size() - record_start_ - 9, 8);
  return record_start_;
}

std::size_t RecordBuilder::begin_prefixed(int width_bytes) {
  const std::size_t at = bytes_.size();
  little_endian(0, width_bytes);
  return at;
}

void RecordBuilder::end_prefixed(std::size_t at, int width_bytes) {
  const std::uint64_t length = bytes_.size() - at - static_cast<std::size_t>(width_bytes);
  if (width_bytes == 4 && length > 0xffffffffULL) throw std::length_error("an MCAP field longer than 4 GiB");
  patch(at, length, width_bytes);
}

}  // namespace roadcast::mcap
