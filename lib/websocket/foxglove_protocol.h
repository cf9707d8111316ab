// The Foxglove WebSocket protocol (foxglove.websocket.v1, github.com/foxglove/ws-protocol
// docs/spec.md), the server's side of one connection, free of sockets: the messages the server
// sends (serverInfo, advertise, status as JSON; message data as binary: opcode 1, the
// subscription id as uint32 and the receive time as uint64 ns, both little-endian, then the
// payload) and the client's subscribe / unsubscribe, checked and applied. Compiled as C++17 with
// the server (websocketpp does not build as C++20).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace roadcast::websocket {

inline constexpr const char* kFoxgloveSubprotocol = "foxglove.websocket.v1";

struct Channel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;         // of the messages: json
  std::string schema_name;      // foxglove.SceneUpdate, ...
  std::string schema;           // the schema's text
  std::string schema_encoding;  // jsonschema
};

std::string server_info_message(const std::string& name, const std::string& session_id);
std::string advertise_message(const std::vector<Channel>& channels);
enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };
std::string status_message(StatusLevel level, const std::string& text);
std::string message_data(std::uint32_t subscription_id, std::uint64_t receive_ns, std::string_view payload);

// One client's subscriptions to the advertised channels.
class FoxgloveSession {
 public:
  static constexpr std::size_t kMaxProblemsListed = 4;

  explicit FoxgloveSession(std::vector<std::uint32_t> channel_ids, std::size_t max_subscriptions = 64);

  // A text message of the client: subscribe and unsubscribe are applied, each subscription on
  // its own; what is refused (not JSON, an unknown op, a channel not advertised, a subscription id
  // in use, a second subscription of a channel, too many) is answered by the returned status
  // message and counted, and changes nothing else. One reply per message, listing at most
  // kMaxProblemsListed of its problems, each cut short: well under 1 KB.
  std::optional<std::string> handle_text(std::string_view text);

  // The client's subscription to a channel, if it has one.
  std::optional<std::uint32_t> subscription_of(std::uint32_t channel_id) const;
  std::size_t subscriptions() const { return channel_of_subscription_.size(); }
  std::uint64_t refused() const { return refused_; }

 private:
  std::vector<std::uint32_t> channel_ids_;
  std::size_t max_subscriptions_;
  std::map<std::uint32_t, std::uint32_t> channel_of_subscription_;
  std::map<std::uint32_t, std::uint32_t> subscription_of_channel_;
  std::uint64_t refused_ = 0;
};

}  // namespace roadcast::websocket
