// Reading a fuzzer's bytes as a sequence of records, so one input can be many samples arriving
// over time: each record is [u8 clock advance, in 10 ms][u16 little-endian length][payload]. A
// truncated last record is cut at the end of the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace roadcast::fuzz {

struct Record {
  std::int64_t clock_advance_ns = 0;
  std::string_view payload;
};

class RecordReader {
 public:
  RecordReader(const std::uint8_t* data, std::size_t size) : data_(reinterpret_cast<const char*>(data)), size_(size) {}

  std::optional<Record> next() {
    if (size_ - pos_ < 3) return std::nullopt;
    Record r;
    r.clock_advance_ns = static_cast<std::int64_t>(static_cast<std::uint8_t>(data_[pos_])) * 10'000'000;
    const std::size_t length =
        static_cast<std::uint8_t>(data_[pos_ + 1]) | static_cast<std::size_t>(static_cast<std::uint8_t>(data_[pos_ + 2])) << 8;
    pos_ += 3;
    const std::size_t n = length < size_ - pos_ ? length : size_ - pos_;
    r.payload = std::string_view(data_ + pos_, n);
    pos_ += n;
    return r;
  }

 private:
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace roadcast::fuzz
