// Reads an MCAP file written by McapWriter or any other writer of the specification: checked whole
// when opened (the magic at both ends, the Footer, the summary's CRC), so that a file cut short is
// refused before anything is played from it; then its messages in file order, chunk by chunk, each
// chunk's CRC checked (a chunk above 256 MiB uncompressed is refused). Every refusal is an McapError naming the file, the byte and the
// reason.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "mcap/mcap_writer.h"

namespace roadcast::mcap {

class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::vector<std::uint8_t> data;
};

// True when the file begins with MCAP's magic (what it is, not whether it is whole).
bool is_mcap_file(const std::string& path);

class McapReader {
 public:
  explicit McapReader(const std::string& path);

  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }
  // Those read so far: a channel is known once next() has passed its record (the summary's are
  // not read), which is always before its first message.
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }

  // The next message in the file; false after the last.
  bool next(McapMessage& message);

 private:
  [[noreturn]] void fail(std::uint64_t at, const std::string& why) const;
  std::vector<std::uint8_t> read_bytes(std::uint64_t at, std::uint64_t size);
  // The records of one chunk or of the data section; true when `message` was filled.
  bool take_record(std::uint8_t opcode, const std::uint8_t* content, std::uint64_t size, std::uint64_t at, McapMessage& message);
  void check_footer();

  std::string path_;
  std::ifstream file_;
  std::uint64_t file_size_ = 0;
  std::uint64_t offset_ = 0;  // next record of the data section
  bool data_end_ = false;
  std::string profile_, library_;
  std::map<std::uint16_t, Channel> channels_;
  std::map<std::uint16_t, Schema> schemas_;
  // The chunk being read: its records and the next one's place in them.
  std::vector<std::uint8_t> chunk_;
  std::uint64_t chunk_at_ = 0;  // the chunk's offset in the file, for errors
  std::size_t chunk_offset_ = 0;
};

}  // namespace roadcast::mcap
