#include "mcap/mcap_writer.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include "mcap/crc32.h"
#include "mcap/opcode.h"
#include <spdlog/spdlog.h>

namespace roadcast::mcap {
namespace {

void schema_record(RecordBuilder& out, std::uint16_t id, const Schema& s) {
  out.begin_record(static_cast<std::uint8_t>(Opcode::kSchema));
  out.u16(id);
  out.string(s.name);
  out.string(s.encoding);
  out.u32(static_cast<std::uint32_t>(s.data.size()));
  out.raw(reinterpret_cast<const std::uint8_t*>(s.data.data()), s.data.size());
  out.end_record();
}

void channel_record(RecordBuilder& out, std::uint16_t id, const Channel& c) {
  out.begin_record(static_cast<std::uint8_t>(Opcode::kChannel));
  out.u16(id);
  out.u16(c.schema_id);
  out.string(c.topic);
  out.string(c.message_encoding);
  out.string_map(c.metadata);
  out.end_record();
}

constexpr std::uint64_t kFooterContentBytes = 8 + 8 + 4;

bool operator==(const Schema& a, const Schema& b) { return a.name == b.name && a.encoding == b.encoding && a.data == b.data; }

}  // namespace

McapWriter::McapWriter(const std::string& path, WriterOptions options) : path_(path), options_(std::move(options)) {
  if (!compression_available(options_.compression)) throw std::invalid_argument("this build cannot compress with zstd");
  if (options_.chunk_size_bytes == 0) throw std::invalid_argument("an MCAP chunk size of 0 bytes");
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (options_.replace_existing ? O_TRUNC : O_EXCL);
  fd_ = ::open(path.c_str(), flags, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  RecordBuilder head;
  head.raw(kMagic.data(), kMagic.size());
  head.begin_record(static_cast<std::uint8_t>(Opcode::kHeader));
  head.string(options_.profile);
  head.string(options_.library);
  head.end_record();
  try {
    write_whole([&] { write_file(head.bytes(), true); });
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (const std::exception& e) {
    spdlog::error("{}: not finished: {}", path_, e.what());
  }
  if (fd_ >= 0) ::close(fd_);
}

void McapWriter::write_file(const std::vector<std::uint8_t>& bytes, bool data_section) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (data_section) data_crc_ = crc32_update(data_crc_, bytes.data(), bytes.size());
  stats_.file_bytes += bytes.size();
}

template <typename Write>
void McapWriter::write_whole(Write&& write) {
  try {
    write();
    if (::fdatasync(fd_) != 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
    on_disk_ = stats_;
    on_disk_crc_ = data_crc_;
  } catch (const std::exception& e) {
    if (!failure_) failure_ = e.what();
    // Cut back so that the file ends with its last whole write; what it holds is what that left.
    if (::ftruncate(fd_, static_cast<off_t>(on_disk_.file_bytes)) != 0 ||
        ::lseek(fd_, static_cast<off_t>(on_disk_.file_bytes), SEEK_SET) < 0) {
      failure_ = *failure_ + "; and it could not be cut back to its last whole chunk: " + std::strerror(errno);
    }
    stats_ = on_disk_;
    data_crc_ = on_disk_crc_;
    throw;
  }
}

std::uint16_t McapWriter::add_schema(const Schema& schema) {
  for (std::size_t i = 0; i < schemas_.size(); ++i) {
    if (schemas_[i] == schema) return static_cast<std::uint16_t>(i + 1);
  }
  if (schemas_.size() >= 0xffff) throw std::length_error("more than 65535 MCAP schemas");
  schemas_.push_back(schema);
  const auto id = static_cast<std::uint16_t>(schemas_.size());
  schema_record(chunk_, id, schema);
  return id;
}

std::uint16_t McapWriter::add_channel(const Channel& channel) {
  if (channel.schema_id == 0 || channel.schema_id > schemas_.size()) {
    throw std::invalid_argument("channel " + channel.topic + " names a schema not added");
  }
  if (channels_.size() >= 0xffff) throw std::length_error("more than 65535 MCAP channels");
  channels_.push_back(channel);
  const auto id = static_cast<std::uint16_t>(channels_.size());
  channel_record(chunk_, id, channel);
  return id;
}

void McapWriter::write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                               const std::uint8_t* data, std::size_t size) {
  if (closed_) throw std::logic_error(path_ + " is closed");
  if (failure_) throw std::runtime_error(*failure_);
  if (channel_id == 0 || channel_id > channels_.size()) throw std::invalid_argument("a message on a channel not added");
  chunk_messages_[channel_id].emplace_back(log_time_ns, chunk_.size());
  chunk_.begin_record(static_cast<std::uint8_t>(Opcode::kMessage));
  chunk_.u16(channel_id);
  chunk_.u32(sequence);
  chunk_.u64(log_time_ns);
  chunk_.u64(publish_time_ns);
  chunk_.raw(data, size);
  chunk_.end_record();
  chunk_start_ns_ = chunk_has_messages_ ? std::min(chunk_start_ns_, log_time_ns) : log_time_ns;
  chunk_end_ns_ = chunk_has_messages_ ? std::max(chunk_end_ns_, log_time_ns) : log_time_ns;
  chunk_has_messages_ = true;
  stats_.message_start_time_ns = stats_.message_count == 0 ? log_time_ns : std::min(stats_.message_start_time_ns, log_time_ns);
  stats_.message_end_time_ns = std::max(stats_.message_end_time_ns, log_time_ns);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  if (chunk_.size() >= options_.chunk_size_bytes) close_chunk();
}

void McapWriter::close_chunk() {
  if (chunk_.empty()) return;
  if (failure_) throw std::runtime_error(*failure_);
  const bool zstd = options_.compression == Compression::kZstd;
  const std::vector<std::uint8_t> zstd_records = zstd ? zstd_compress(chunk_.bytes()) : std::vector<std::uint8_t>();
  const std::vector<std::uint8_t>& records = zstd ? zstd_records : chunk_.bytes();
  const std::string compression = compression_field(options_.compression);
  ChunkIndex index{};
  index.start_ns = chunk_has_messages_ ? chunk_start_ns_ : 0;
  index.end_ns = chunk_has_messages_ ? chunk_end_ns_ : 0;
  index.offset = stats_.file_bytes;
  index.compressed_size = records.size();
  index.uncompressed_size = chunk_.size();

  // The Chunk record up to its records, which go to the file from their own buffer, uncopied;
  // so its length is computed, not patched.
  RecordBuilder head;
  head.u8(static_cast<std::uint8_t>(Opcode::kChunk));
  head.u64(8 + 8 + 8 + 4 + (4 + compression.size()) + 8 + records.size());
  head.u64(index.start_ns);
  head.u64(index.end_ns);
  head.u64(index.uncompressed_size);
  head.u32(crc32_update(0, chunk_.bytes().data(), chunk_.size()));
  head.string(compression);
  head.u64(records.size());
  index.length = head.size() + records.size();
  // Message indexes in time order (a wall clock can step back between two messages).
  RecordBuilder indexes;
  for (auto& [channel, entries] : chunk_messages_) {
    std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    index.message_index_offsets[channel] = index.offset + index.length + indexes.size();
    indexes.begin_record(static_cast<std::uint8_t>(Opcode::kMessageIndex));
    indexes.u16(channel);
    const std::size_t at = indexes.begin_prefixed(4);
    for (const auto& [time_ns, offset] : entries) {
      indexes.u64(time_ns);
      indexes.u64(offset);
    }
    indexes.end_prefixed(at, 4);
    indexes.end_record();
  }
  index.index_length = indexes.size();
  // Once tried, the chunk leaves memory whether or not it reached the file.
  struct Clear {
    McapWriter& w;
    ~Clear() {
      w.chunk_.clear();
      w.chunk_messages_.clear();
      w.chunk_has_messages_ = false;
    }
  } clear{*this};
  write_whole([&] {
    write_file(head.bytes(), true);
    write_file(records, true);
    write_file(indexes.bytes(), true);
    ++stats_.chunk_count;
  });
  chunk_indexes_.push_back(index);
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  try {
    close_chunk();
  } catch (const std::runtime_error&) {
    // Kept in failure(); the summary still describes the whole chunks before it.
  }
  write_whole([&] {
    RecordBuilder end;
    end.begin_record(static_cast<std::uint8_t>(Opcode::kDataEnd));
    end.u32(data_crc_);
    end.end_record();
    write_file(end.bytes(), false);
    write_summary();
  });
  finished_ = true;
}

void McapWriter::write_summary() {
  const std::uint64_t summary_start = stats_.file_bytes;
  RecordBuilder s;
  // Grouped by opcode, each group's place kept for its Summary Offset.
  struct Group {
    Opcode opcode;
    std::size_t start, end;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode op, auto&& write_records) {
    const std::size_t start = s.size();
    write_records();
    if (s.size() > start) groups.push_back({op, start, s.size()});
  };
  group(Opcode::kSchema, [&] {
    for (std::size_t i = 0; i < schemas_.size(); ++i) schema_record(s, static_cast<std::uint16_t>(i + 1), schemas_[i]);
  });
  group(Opcode::kChannel, [&] {
    for (std::size_t i = 0; i < channels_.size(); ++i) channel_record(s, static_cast<std::uint16_t>(i + 1), channels_[i]);
  });
  group(Opcode::kChunkIndex, [&] {
    for (const ChunkIndex& c : chunk_indexes_) {
      s.begin_record(static_cast<std::uint8_t>(Opcode::kChunkIndex));
      s.u64(c.start_ns);
      s.u64(c.end_ns);
      s.u64(c.offset);
      s.u64(c.length);
      s.channel_map(c.message_index_offsets);
      s.u64(c.index_length);
      s.string(compression_field(options_.compression));
      s.u64(c.compressed_size);
      s.u64(c.uncompressed_size);
      s.end_record();
    }
  });
  group(Opcode::kStatistics, [&] {
    s.begin_record(static_cast<std::uint8_t>(Opcode::kStatistics));
    s.u64(stats_.message_count);
    s.u16(static_cast<std::uint16_t>(schemas_.size()));
    s.u32(static_cast<std::uint32_t>(channels_.size()));
    s.u32(0);  // attachments
    s.u32(0);  // metadata
    s.u32(stats_.chunk_count);
    s.u64(stats_.message_start_time_ns);
    s.u64(stats_.message_end_time_ns);
    s.channel_map(stats_.channel_message_counts);
    s.end_record();
  });
  const std::uint64_t summary_offset_start = summary_start + s.size();
  for (const Group& g : groups) {
    s.begin_record(static_cast<std::uint8_t>(Opcode::kSummaryOffset));
    s.u8(static_cast<std::uint8_t>(g.opcode));
    s.u64(summary_start + g.start);
    s.u64(g.end - g.start);
    s.end_record();
  }
  // The Footer by hand: its CRC covers the summary through the footer's own fields before the CRC,
  // its length included, so that must be written first.
  s.u8(static_cast<std::uint8_t>(Opcode::kFooter));
  s.u64(kFooterContentBytes);
  s.u64(summary_start);
  s.u64(groups.empty() ? 0 : summary_offset_start);
  s.u32(crc32_update(0, s.bytes().data(), s.size()));
  s.raw(kMagic.data(), kMagic.size());
  write_file(s.bytes(), false);
}

}  // namespace roadcast::mcap
