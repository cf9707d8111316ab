#include "mcap/topic_recording.h"

#include <vector>

namespace roadcast::mcap {

TopicRecording::TopicRecording(const std::string& path, WriterOptions options, std::chrono::steady_clock::duration max_chunk_age)
    : writer_(path, std::move(options)), max_chunk_age_(max_chunk_age) {}

void TopicRecording::offer(const std::string& topic, const std::string& writer_id, const OfferedQos& qos) {
  std::lock_guard lock(mutex_);
  auto& writers = offered_[topic];
  if (writers.size() >= kMaxWritersPerTopic && writers.count(writer_id) == 0) return;
  writers[writer_id] = qos;
}

void TopicRecording::forget_writer(const std::string& topic, const std::string& writer_id) {
  std::lock_guard lock(mutex_);
  if (const auto it = offered_.find(topic); it != offered_.end()) it->second.erase(writer_id);
}

std::uint16_t TopicRecording::channel_for(const std::string& topic, const Schema& schema) {
  if (const auto it = channels_.find(topic); it != channels_.end()) return it->second;
  std::vector<OfferedQos> writers;
  if (const auto it = offered_.find(topic); it != offered_.end()) {
    for (const auto& [id, qos] : it->second) writers.push_back(qos);
  }
  Channel channel;
  channel.topic = topic;
  channel.message_encoding = "cdr";
  channel.schema_id = writer_.add_schema(schema);
  channel.metadata["offered_qos_profiles"] = offered_qos_profiles_yaml(writers);
  const std::uint16_t id = writer_.add_channel(channel);
  channels_[topic] = id;
  return id;
}

void TopicRecording::record(const std::string& topic, const Schema& schema, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                            const std::uint8_t* data, std::size_t size) {
  std::lock_guard lock(mutex_);
  if (closed_ || writer_.failure()) return;
  if (!writer_.chunk_open()) chunk_opened_ = std::chrono::steady_clock::now();
  guarded([&] {
    const std::uint16_t channel = channel_for(topic, schema);
    writer_.write_message(channel, ++sequences_[channel], log_time_ns, publish_time_ns, data, size);
  });
}

template <typename Write>
void TopicRecording::guarded(Write&& write) {
  try {
    write();
  } catch (const std::runtime_error&) {
    // The writer keeps it (failure()); anything else is a bug and propagates.
    if (!writer_.failure()) throw;
  }
}

void TopicRecording::close_chunk_if_old(std::chrono::steady_clock::time_point now) {
  std::lock_guard lock(mutex_);
  if (closed_ || writer_.failure() || !writer_.chunk_open() || !chunk_opened_ || now - *chunk_opened_ < max_chunk_age_) return;
  guarded([&] { writer_.close_chunk(); });
}

bool TopicRecording::close() {
  std::lock_guard lock(mutex_);
  if (!closed_) {
    closed_ = true;
    guarded([&] { writer_.close(); });
  }
  return writer_.finished();
}

std::optional<std::string> TopicRecording::failure() const {
  std::lock_guard lock(mutex_);
  return writer_.failure();
}

WriterStatistics TopicRecording::statistics() const {
  std::lock_guard lock(mutex_);
  return writer_.statistics();
}

}  // namespace roadcast::mcap
