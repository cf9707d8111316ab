#include "mcap/mcap_reader.h"

#include <algorithm>
#include <cstring>

#include "mcap/crc32.h"
#include "mcap/opcode.h"
#include <fmt/format.h>

namespace roadcast::mcap {
namespace {

constexpr std::uint64_t kRecordPrefixBytes = 1 + 8;
constexpr std::uint64_t kFooterRecordBytes = kRecordPrefixBytes + 20;
// A chunk's records are held in memory whole: a claim above this is refused, not allocated
// (roadcast-record's chunks are at most 64 MiB and a message; other writers' a few MiB).
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{256} << 20;

// Little-endian fields out of a record's bytes; running past its end throws with where.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::uint64_t size) : data_(data), size_(size) {}
  std::uint64_t integer(int width_bytes) {
    need(static_cast<std::uint64_t>(width_bytes));
    std::uint64_t v = 0;
    for (int i = 0; i < width_bytes; ++i) v |= static_cast<std::uint64_t>(data_[at_ + static_cast<std::uint64_t>(i)]) << (8 * i);
    at_ += static_cast<std::uint64_t>(width_bytes);
    return v;
  }
  std::uint8_t u8() { return static_cast<std::uint8_t>(integer(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(integer(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(integer(4)); }
  std::uint64_t u64() { return integer(8); }
  const std::uint8_t* bytes(std::uint64_t n) {
    need(n);
    const std::uint8_t* p = data_ + at_;
    at_ += n;
    return p;
  }
  std::string string() {
    const std::uint32_t n = u32();
    return {reinterpret_cast<const char*>(bytes(n)), n};
  }
  std::map<std::string, std::string> string_map() {
    const std::uint32_t n = u32();
    Cursor entries(bytes(n), n);
    std::map<std::string, std::string> m;
    while (entries.remaining() > 0) {
      std::string key = entries.string();
      m[key] = entries.string();
    }
    return m;
  }
  std::uint64_t remaining() const { return size_ - at_; }
  std::uint64_t position() const { return at_; }

 private:
  void need(std::uint64_t n) const {
    if (n > size_ - at_) throw std::out_of_range(fmt::format("a field of {} bytes where {} remain in the record", n, size_ - at_));
  }
  const std::uint8_t* data_;
  std::uint64_t size_;
  std::uint64_t at_ = 0;
};

}  // namespace

bool is_mcap_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::array<char, kMagic.size()> head{};
  if (!f.read(head.data(), static_cast<std::streamsize>(head.size()))) return false;
  return std::equal(head.begin(), head.end(), kMagic.begin(), [](char a, std::uint8_t b) { return static_cast<std::uint8_t>(a) == b; });
}

McapReader::McapReader(const std::string& path) : path_(path), file_(path, std::ios::binary) {
  if (!file_) throw McapError("cannot open " + path + ": " + std::strerror(errno));
  file_.seekg(0, std::ios::end);
  file_size_ = static_cast<std::uint64_t>(file_.tellg());
  if (file_size_ < kMagic.size() || !std::equal(kMagic.begin(), kMagic.end(), read_bytes(0, kMagic.size()).begin())) {
    fail(0, "not an MCAP file (no MCAP magic at its start)");
  }
  check_footer();
  const std::vector<std::uint8_t> prefix = read_bytes(kMagic.size(), kRecordPrefixBytes);
  Cursor p(prefix.data(), prefix.size());
  if (p.u8() != static_cast<std::uint8_t>(Opcode::kHeader)) fail(kMagic.size(), "the first record is not a Header");
  const std::uint64_t length = p.u64();
  const std::vector<std::uint8_t> content = read_bytes(kMagic.size() + kRecordPrefixBytes, length);
  try {
    Cursor c(content.data(), content.size());
    profile_ = c.string();
    library_ = c.string();
  } catch (const std::out_of_range& e) {
    fail(kMagic.size(), std::string("malformed Header: ") + e.what());
  }
  offset_ = kMagic.size() + kRecordPrefixBytes + length;
}

void McapReader::fail(std::uint64_t at, const std::string& why) const {
  throw McapError(fmt::format("{}: at byte {}: {}", path_, at, why));
}

std::vector<std::uint8_t> McapReader::read_bytes(std::uint64_t at, std::uint64_t size) {
  if (at > file_size_ || size > file_size_ - at) {
    fail(at, fmt::format("{} bytes needed, the file ends {} bytes on (cut short?)", size, file_size_ - std::min(at, file_size_)));
  }
  std::vector<std::uint8_t> bytes(size);
  file_.clear();
  file_.seekg(static_cast<std::streamoff>(at));
  if (!file_.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) fail(at, "cannot read");
  return bytes;
}

void McapReader::check_footer() {
  const std::uint64_t least = 2 * kMagic.size() + kFooterRecordBytes;
  if (file_size_ < least) fail(file_size_, "too short for an MCAP file's Footer: the file was cut short");
  const std::vector<std::uint8_t> tail = read_bytes(file_size_ - kMagic.size(), kMagic.size());
  if (!std::equal(kMagic.begin(), kMagic.end(), tail.begin())) {
    fail(file_size_, "no MCAP magic at its end: the file was cut short (a recorder stopped before finishing it?)");
  }
  const std::uint64_t footer_at = file_size_ - kMagic.size() - kFooterRecordBytes;
  const std::vector<std::uint8_t> footer = read_bytes(footer_at, kFooterRecordBytes);
  Cursor c(footer.data(), footer.size());
  if (c.u8() != static_cast<std::uint8_t>(Opcode::kFooter) || c.u64() != 20) fail(footer_at, "no Footer before the closing magic");
  const std::uint64_t summary_start = c.u64();
  c.u64();  // summary offset start
  const std::uint32_t summary_crc = c.u32();
  if (summary_start > footer_at) fail(footer_at, "the Footer's summary start lies beyond it");
  if (summary_crc != 0) {
    const std::uint64_t from = summary_start == 0 ? footer_at : summary_start;
    const std::vector<std::uint8_t> summary = read_bytes(from, file_size_ - kMagic.size() - 4 - from);
    if (crc32_update(0, summary.data(), summary.size()) != summary_crc) fail(from, "the summary's CRC is wrong");
  }
}

bool McapReader::take_record(std::uint8_t opcode, const std::uint8_t* content, std::uint64_t size, std::uint64_t at, McapMessage& message) {
  try {
    Cursor c(content, size);
    switch (static_cast<Opcode>(opcode)) {
      case Opcode::kSchema: {
        Schema s;
        const std::uint16_t id = c.u16();
        s.name = c.string();
        s.encoding = c.string();
        const std::uint32_t n = c.u32();
        s.data.assign(reinterpret_cast<const char*>(c.bytes(n)), n);
        if (id != 0) schemas_[id] = std::move(s);
        return false;
      }
      case Opcode::kChannel: {
        Channel ch;
        const std::uint16_t id = c.u16();
        ch.schema_id = c.u16();
        ch.topic = c.string();
        ch.message_encoding = c.string();
        ch.metadata = c.string_map();
        channels_[id] = std::move(ch);
        return false;
      }
      case Opcode::kMessage: {
        message.channel_id = c.u16();
        message.sequence = c.u32();
        message.log_time_ns = c.u64();
        message.publish_time_ns = c.u64();
        const std::uint64_t n = c.remaining();
        const std::uint8_t* data = c.bytes(n);
        message.data.assign(data, data + n);
        if (channels_.count(message.channel_id) == 0)
          fail(at, fmt::format("a message on channel {}, which no Channel record preceded", message.channel_id));
        return true;
      }
      default:
        return false;  // indexes, attachments, metadata: not needed to play the messages
    }
  } catch (const std::out_of_range& e) {
    fail(at, fmt::format("malformed record (opcode {:#04x}): {}", opcode, e.what()));
  }
}

bool McapReader::next(McapMessage& message) {
  for (;;) {
    while (chunk_offset_ < chunk_.size()) {
      const std::uint64_t at = chunk_offset_;
      std::uint8_t opcode = 0;
      std::uint64_t length = 0;
      try {
        Cursor c(chunk_.data() + at, chunk_.size() - at);
        opcode = c.u8();
        length = c.u64();
        c.bytes(length);
      } catch (const std::out_of_range& e) {
        fail(chunk_at_, fmt::format("a record in the chunk at its byte {} runs past the chunk: {}", at, e.what()));
      }
      chunk_offset_ = at + kRecordPrefixBytes + length;
      if (take_record(opcode, chunk_.data() + at + kRecordPrefixBytes, length, chunk_at_, message)) return true;
    }
    chunk_.clear();
    chunk_offset_ = 0;
    if (data_end_) return false;

    const std::uint64_t at = offset_;
    const std::uint64_t data_limit = file_size_ - kMagic.size() - kFooterRecordBytes;
    if (at + kRecordPrefixBytes > data_limit) fail(at, "the data section ends without a Data End record");
    const std::vector<std::uint8_t> prefix = read_bytes(at, kRecordPrefixBytes);
    Cursor p(prefix.data(), prefix.size());
    const std::uint8_t opcode = p.u8();
    const std::uint64_t length = p.u64();
    if (length > data_limit - at - kRecordPrefixBytes) fail(at, fmt::format("a record of {} bytes runs past the data section", length));
    offset_ = at + kRecordPrefixBytes + length;
    if (opcode == static_cast<std::uint8_t>(Opcode::kDataEnd) || opcode == static_cast<std::uint8_t>(Opcode::kFooter)) {
      data_end_ = true;
      return false;
    }
    if (opcode != static_cast<std::uint8_t>(Opcode::kChunk) && opcode != static_cast<std::uint8_t>(Opcode::kSchema) &&
        opcode != static_cast<std::uint8_t>(Opcode::kChannel) && opcode != static_cast<std::uint8_t>(Opcode::kMessage)) {
      continue;  // message indexes, attachments, metadata
    }
    const std::vector<std::uint8_t> content = read_bytes(at + kRecordPrefixBytes, length);
    if (opcode != static_cast<std::uint8_t>(Opcode::kChunk)) {
      if (take_record(opcode, content.data(), content.size(), at, message)) return true;
      continue;
    }
    try {
      Cursor c(content.data(), content.size());
      c.u64();  // message start time
      c.u64();  // message end time
      const std::uint64_t uncompressed_size = c.u64();
      const std::uint32_t crc = c.u32();
      const std::string compression = c.string();
      const std::uint64_t size = c.u64();
      const std::uint8_t* records = c.bytes(size);
      if (uncompressed_size > kMaxChunkBytes)
        fail(at, fmt::format("a chunk claims {} bytes uncompressed, above the {} read here", uncompressed_size, kMaxChunkBytes));
      chunk_ = decompress(compression, records, size, uncompressed_size);
      if (crc != 0 && crc32_update(0, chunk_.data(), chunk_.size()) != crc) fail(at, "the chunk's CRC is wrong");
    } catch (const std::out_of_range& e) {
      fail(at, std::string("malformed Chunk: ") + e.what());
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const McapError*>(&e) != nullptr) throw;
      fail(at, e.what());
    }
    chunk_at_ = at;
  }
}

}  // namespace roadcast::mcap
