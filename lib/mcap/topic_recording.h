// A recording of topics into one MCAP file, shared by the threads that receive them: a channel
// per topic, made when its first message arrives, with the topic's schema and the QoS its
// writers offered (offered_qos_profiles); each message numbered per channel and stamped with the
// time it was received. An open chunk is closed once it reaches the writer's size or once it is
// older than max_chunk_age on the recorder's own steady clock, so that a recorder killed loses at
// most that much. A write that fails (a full disk) ends the recording: nothing is recorded after it,
// failure() says why, and close() finishes the file over its whole chunks if the disk lets it.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "mcap/mcap_writer.h"
#include "mcap/offered_qos.h"

namespace roadcast::mcap {

class TopicRecording {
 public:
  static constexpr std::size_t kMaxWritersPerTopic = 256;

  TopicRecording(const std::string& path, WriterOptions options, std::chrono::steady_clock::duration max_chunk_age);

  // A writer on `topic` offers `qos` (by writer id; a writer seen again replaces what it offered);
  // forget_writer when it leaves. A channel lists the writers known when it is made. At most
  // kMaxWritersPerTopic are kept per topic (a participant can announce writers without end).
  void offer(const std::string& topic, const std::string& writer_id, const OfferedQos& qos);
  void forget_writer(const std::string& topic, const std::string& writer_id);

  void record(const std::string& topic, const Schema& schema, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
              const std::uint8_t* data, std::size_t size);
  // Closes the open chunk if it is older than max_chunk_age at `now`; the owner calls it often.
  void close_chunk_if_old(std::chrono::steady_clock::time_point now);
  // Finishes the file (summary, footer); nothing is recorded after it. Returns whether the summary
  // was written (false: the file ends with its last whole chunk, for a streaming reader).
  bool close();

  WriterStatistics statistics() const;
  // The write that failed, if one did; the owner checks it often and stops.
  std::optional<std::string> failure() const;

 private:
  std::uint16_t channel_for(const std::string& topic, const Schema& schema);
  // Runs a write of the writer's; one that fails is kept in failure(), not thrown (it runs on the
  // threads that receive the samples).
  template <typename Write>
  void guarded(Write&& write);

  mutable std::mutex mutex_;
  McapWriter writer_;
  std::chrono::steady_clock::duration max_chunk_age_;
  std::optional<std::chrono::steady_clock::time_point> chunk_opened_;
  bool closed_ = false;
  std::map<std::string, std::map<std::string, OfferedQos>> offered_;  // topic -> writer -> QoS
  std::map<std::string, std::uint16_t> channels_;                     // topic -> channel id
  std::map<std::uint16_t, std::uint32_t> sequences_;                  // channel -> last sequence
};

}  // namespace roadcast::mcap
