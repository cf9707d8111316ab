// A Foxglove WebSocket server (foxglove.websocket.v1) on Debian's websocketpp and standalone
// asio, in a thread of its own: it advertises a fixed set of channels, keeps each client's
// subscriptions (FoxgloveSession) and sends what is published to the clients subscribed; on the
// same port it answers plain HTTP GETs with a few fixed files (roadcast-view's page). A client too
// slow to take what is sent is skipped, message by message, while more than max_buffered_bytes
// wait for it, and counted; one that does not read the replies to its own messages past that is
// closed: a viewer never holds the server's memory or the publishers up. Every connection, its
// handshake pending or not, counts against max_clients from the moment it is accepted, and a
// browser's request is answered only from the pages OriginPolicy allows. A channel may hold one
// latched message that each client gets as it subscribes.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "websocket/foxglove_protocol.h"
#include "websocket/request_origin.h"

namespace roadcast::websocket {

struct ServerOptions {
  std::string address = "127.0.0.1";
  std::uint16_t port = 8765;  // 0: any free port (port() tells)
  std::string name = "roadcast-view";
  std::size_t max_clients = 16;                // connections at once, handshakes pending and HTTP requests included
  std::size_t max_buffered_bytes = 16u << 20;  // per client
  std::size_t max_client_message_bytes = 64u << 10;
  OriginPolicy origins;
};

struct HttpFile {
  std::string path;  // "/", "/view.js", ...
  std::string content_type;
  std::string body;
};

struct ServerStats {
  std::uint64_t clients = 0;                // connected now
  std::uint64_t connections = 0;            // accepted in all
  std::uint64_t connections_refused = 0;    // at max_clients, or without the subprotocol
  std::uint64_t connections_forbidden = 0;  // a Host or an Origin OriginPolicy refuses
  std::uint64_t clients_closed = 0;         // not reading the replies to their own messages
  std::uint64_t messages_sent = 0;
  std::uint64_t messages_skipped = 0;  // a slow client's
  std::uint64_t client_messages_refused = 0;
  std::uint64_t http_requests = 0;
};

class FoxgloveServer {
 public:
  // Listens at once; throws std::runtime_error saying why when it cannot (the address in use, ...).
  FoxgloveServer(ServerOptions options, std::vector<Channel> channels, std::vector<HttpFile> files);
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  std::uint16_t port() const;
  // Thread-safe: sends the payload on the channel to every client subscribed to it.
  void publish(std::uint32_t channel_id, std::uint64_t receive_ns, std::string payload);
  // Thread-safe: the channel's one message (roadcast-view's map), sent to the clients subscribed
  // now and then to each client as it subscribes, as a transient-local topic's last sample is.
  // It replaces the one latched before.
  void latch(std::uint32_t channel_id, std::uint64_t receive_ns, std::string payload);
  // Thread-safe: whether any client is subscribed to the channel now (a payload nobody takes
  // need not be made).
  bool subscribed(std::uint32_t channel_id) const;
  ServerStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roadcast::websocket
