// Writes an indexed, chunked MCAP file (https://mcap.dev/spec, major version 0): the Header, a
// data section of Chunks (each holding the Schema and Channel records first used in it and its
// Messages) each followed by its Message Indexes, then Data End, a summary (Schemas, Channels,
// Chunk Indexes, Statistics), Summary Offsets, the Footer. Every chunk carries the CRC32 of its
// records, Data End that of the data section, the Footer that of the summary.
//
// A chunk goes to the file, and to the disk (fdatasync), when it reaches chunk_size_bytes or when
// the owner closes it (the recorder does so on its own clock): a writer killed at any point, or a
// machine that loses power, leaves every message of its complete chunks readable by a reader that
// streams the file from its start. A write that fails (a full disk) is undone: the file is cut back
// to its last whole chunk, nothing more is written to the data section, and close() still tries to
// finish the file (Data End, summary, Footer) over what it holds.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mcap/chunk_compression.h"
#include "mcap/record_builder.h"

namespace roadcast::mcap {

struct Schema {
  std::string name;      // e.g. roadcast_msgs/msg/AgentFrame
  std::string encoding;  // ros2msg, omgidl, ...
  std::string data;
};

struct Channel {
  std::string topic;
  std::string message_encoding;  // cdr
  std::uint16_t schema_id = 0;
  std::map<std::string, std::string> metadata;
};

struct WriterOptions {
  std::string profile;  // the Header's: "ros2" for the ROS 2 form, "" otherwise
  std::string library;  // the Header's: who wrote the file
  std::uint64_t chunk_size_bytes = 1u << 20;
  Compression compression = Compression::kNone;
  bool replace_existing = false;  // an existing file is refused unless set
};

// What the file holds so far.
struct WriterStatistics {
  std::uint64_t message_count = 0;
  std::uint32_t chunk_count = 0;  // chunks written to the file
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
  std::uint64_t file_bytes = 0;  // written to the file
};

class McapWriter {
 public:
  // Creates the file (replacing one only if options.replace_existing); throws std::runtime_error
  // naming it when it cannot.
  McapWriter(const std::string& path, WriterOptions options);
  // Finishes the file if close() was not called (errors are logged, not thrown).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // The id of that schema, added if it is new (ids from 1).
  std::uint16_t add_schema(const Schema& schema);
  // The id of a new channel (ids from 1); its schema must have been added.
  std::uint16_t add_channel(const Channel& channel);
  void write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                     const std::uint8_t* data, std::size_t size);
  // Writes the open chunk, if it holds anything, and its message indexes, and syncs the file. A
  // failed write throws std::runtime_error, the chunk lost and the file as it was before it.
  void close_chunk();
  bool chunk_open() const { return !chunk_.empty(); }
  // Closes the last chunk and writes Data End, the summary and the Footer. Once. Throws if the
  // summary cannot be written (the file then ends with its last whole chunk).
  void close();

  const WriterStatistics& statistics() const { return stats_; }
  const std::string& path() const { return path_; }
  // The first write that failed, if one did: the data section ends before it.
  const std::optional<std::string>& failure() const { return failure_; }
  // Whether close() wrote the summary and the Footer.
  bool finished() const { return finished_; }

 private:
  struct ChunkIndex {
    std::uint64_t start_ns, end_ns, offset, length, index_length, compressed_size, uncompressed_size;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  };
  void write_file(const std::vector<std::uint8_t>& bytes, bool data_section);
  // Runs `write` (one chunk, or the summary) whole or not at all: a failure cuts the file back to
  // where it was, restores the statistics, keeps the first failure and rethrows.
  template <typename Write>
  void write_whole(Write&& write);
  void write_summary();

  std::string path_;
  WriterOptions options_;
  int fd_ = -1;
  bool closed_ = false;
  bool finished_ = false;
  std::optional<std::string> failure_;
  std::uint32_t data_crc_ = 0;
  WriterStatistics on_disk_;  // the statistics as of the last whole write
  std::uint32_t on_disk_crc_ = 0;
  std::vector<Schema> schemas_;    // id = index + 1
  std::vector<Channel> channels_;  // id = index + 1
  RecordBuilder chunk_;            // the open chunk's records, uncompressed
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  bool chunk_has_messages_ = false;
  // Per channel of the open chunk: (log time, offset in the chunk's records) of each message.
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_messages_;
  std::vector<ChunkIndex> chunk_indexes_;
  WriterStatistics stats_;
};

}  // namespace roadcast::mcap
