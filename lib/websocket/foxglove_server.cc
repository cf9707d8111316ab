#include "websocket/foxglove_server.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace roadcast::websocket {
namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;

std::string session_id_now() {
  return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

}  // namespace

struct FoxgloveServer::Impl {
  ServerOptions options;
  std::vector<Channel> channels;
  std::vector<HttpFile> files;
  std::vector<std::uint32_t> channel_ids;
  std::string session_id = session_id_now();
  Server server;
  std::thread thread;
  // Touched on the server's thread only.
  std::map<Handle, FoxgloveSession, std::owner_less<Handle>> sessions;
  std::vector<Handle> connections;  // accepted and not yet gone: pending, open or HTTP
  mutable std::mutex stats_mutex;
  ServerStats stats;
  std::map<std::uint32_t, std::size_t> subscribers;  // per channel; under stats_mutex
  struct Latched {
    std::uint64_t receive_ns = 0;
    std::string payload;
  };
  std::map<std::uint32_t, Latched> latched;  // per channel; on the server's thread

  // After a client's subscriptions change: the clients subscribed to each channel.
  void count_subscribers() {
    std::map<std::uint32_t, std::size_t> counts;
    for (const auto& [h, session] : sessions) {
      for (const std::uint32_t c : channel_ids) counts[c] += session.subscription_of(c).has_value();
    }
    std::lock_guard lock(stats_mutex);
    subscribers = std::move(counts);
  }
  std::uint16_t port = 0;
  // Payloads published and not yet sent out: bounded, so that a stalled server thread skips
  // messages rather than queueing them without end.
  static constexpr int kMaxQueued = 16;
  std::atomic<int> queued = 0;

  void count(std::uint64_t ServerStats::*field, std::uint64_t n = 1) {
    std::lock_guard lock(stats_mutex);
    stats.*field += n;
  }

  // At accept, before any byte is read: a connection over max_clients is shut at once, so that
  // handshakes left pending cannot hold more than that many sockets.
  void accepted(Handle h) {
    connections.erase(std::remove_if(connections.begin(), connections.end(), [](const Handle& c) { return c.expired(); }),
                      connections.end());
    if (connections.size() < options.max_clients) {
      connections.push_back(h);
      return;
    }
    count(&ServerStats::connections_refused);
    asio::error_code ec;
    server.get_con_from_hdl(h)->get_raw_socket().shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  }

  // Why the request is not answered, if a browser's page may not have it.
  std::optional<std::string> forbidden(const Server::connection_ptr& c) {
    auto refusal = request_refusal(options.origins, c->get_request_header("Host"), c->get_request_header("Origin"));
    if (refusal) {
      count(&ServerStats::connections_forbidden);
      c->set_status(websocketpp::http::status_code::forbidden);
      c->append_header("Content-Type", "text/plain");
      c->set_body(*refusal + "\n");
    }
    return refusal;
  }

  bool validate(Handle h) {
    const Server::connection_ptr c = server.get_con_from_hdl(h);
    if (forbidden(c)) return false;
    for (const std::string& p : c->get_requested_subprotocols()) {
      if (p == kFoxgloveSubprotocol) {
        c->select_subprotocol(p);
        return true;
      }
    }
    count(&ServerStats::connections_refused);
    return false;
  }

  void send_text(Handle h, const std::string& text) {
    websocketpp::lib::error_code ec;
    const Server::connection_ptr c = server.get_con_from_hdl(h, ec);
    if (ec || c->get_state() != websocketpp::session::state::open) return;
    if (c->get_buffered_amount() > options.max_buffered_bytes) {
      count(&ServerStats::clients_closed);
      c->close(websocketpp::close::status::policy_violation, "not reading what is sent", ec);
      return;
    }
    c->send(text, websocketpp::frame::opcode::text);
  }

  void open(Handle h) {
    sessions.emplace(h, FoxgloveSession(channel_ids));
    {
      std::lock_guard lock(stats_mutex);
      stats.clients = sessions.size();
      ++stats.connections;
    }
    send_text(h, server_info_message(options.name, session_id));
    send_text(h, advertise_message(channels));
  }

  void close(Handle h) {
    sessions.erase(h);
    count_subscribers();
    std::lock_guard lock(stats_mutex);
    stats.clients = sessions.size();
  }

  void message(Handle h, const Server::message_ptr& m) {
    const auto it = sessions.find(h);
    if (it == sessions.end()) return;
    if (m->get_opcode() != websocketpp::frame::opcode::text) {
      count(&ServerStats::client_messages_refused);
      send_text(h, status_message(StatusLevel::kError, "this server takes no binary messages from clients"));
      return;
    }
    const std::uint64_t before = it->second.refused();
    std::map<std::uint32_t, std::optional<std::uint32_t>> latched_before;
    for (const auto& [channel, l] : latched) latched_before[channel] = it->second.subscription_of(channel);
    if (const auto reply = it->second.handle_text(m->get_payload())) send_text(h, *reply);
    count_subscribers();
    count(&ServerStats::client_messages_refused, it->second.refused() - before);
    for (const auto& [channel, l] : latched) {
      const auto now = it->second.subscription_of(channel);
      if (now && now != latched_before[channel]) send_data(h, *now, l.receive_ns, l.payload);
    }
  }

  void http(Handle h) {
    const Server::connection_ptr c = server.get_con_from_hdl(h);
    count(&ServerStats::http_requests);
    if (forbidden(c)) return;
    std::string path = c->get_resource();
    path = path.substr(0, path.find('?'));
    for (const HttpFile& f : files) {
      if (f.path == path && c->get_request().get_method() == "GET") {
        c->set_status(websocketpp::http::status_code::ok);
        c->append_header("Content-Type", f.content_type);
        c->append_header("Cache-Control", "no-store");
        c->set_body(f.body);
        return;
      }
    }
    c->set_status(websocketpp::http::status_code::not_found);
    c->append_header("Content-Type", "text/plain");
    c->set_body("not found: " + path + "\n");
  }

  // A message to one subscription; skipped, and counted, while the client has too much unsent.
  void send_data(Handle h, std::uint32_t subscription, std::uint64_t receive_ns, const std::string& payload) {
    websocketpp::lib::error_code ec;
    const Server::connection_ptr c = server.get_con_from_hdl(h, ec);
    if (ec) return;
    if (c->get_buffered_amount() > options.max_buffered_bytes) {
      count(&ServerStats::messages_skipped);
      return;
    }
    c->send(message_data(subscription, receive_ns, payload), websocketpp::frame::opcode::binary);
    count(&ServerStats::messages_sent);
  }

  void send_to_subscribers(std::uint32_t channel_id, std::uint64_t receive_ns, const std::string& payload) {
    for (auto& [h, session] : sessions) {
      if (const auto subscription = session.subscription_of(channel_id)) send_data(h, *subscription, receive_ns, payload);
    }
  }
};

FoxgloveServer::FoxgloveServer(ServerOptions options, std::vector<Channel> channels, std::vector<HttpFile> files)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = std::move(options);
  m.channels = std::move(channels);
  m.files = std::move(files);
  for (const Channel& c : m.channels) m.channel_ids.push_back(c.id);
  m.server.clear_access_channels(websocketpp::log::alevel::all);
  m.server.clear_error_channels(websocketpp::log::elevel::all);
  m.server.init_asio();
  m.server.set_reuse_addr(true);
  m.server.set_max_message_size(m.options.max_client_message_bytes);
  m.server.set_max_http_body_size(m.options.max_client_message_bytes);
  m.server.set_tcp_post_init_handler([&m](Handle h) { m.accepted(h); });
  m.server.set_validate_handler([&m](Handle h) { return m.validate(h); });
  m.server.set_open_handler([&m](Handle h) { m.open(h); });
  m.server.set_close_handler([&m](Handle h) { m.close(h); });
  m.server.set_message_handler([&m](Handle h, Server::message_ptr msg) { m.message(h, msg); });
  m.server.set_http_handler([&m](Handle h) { m.http(h); });
  asio::error_code ec;
  const asio::ip::address address = asio::ip::make_address(m.options.address, ec);
  if (ec) throw std::runtime_error("not an IP address: \"" + m.options.address + "\"");
  m.server.listen(asio::ip::tcp::endpoint(address, m.options.port), ec);
  if (ec) throw std::runtime_error("cannot listen on " + m.options.address + ":" + std::to_string(m.options.port) + ": " + ec.message());
  m.server.start_accept(ec);
  if (ec) throw std::runtime_error("cannot accept on " + m.options.address + ":" + std::to_string(m.options.port) + ": " + ec.message());
  m.port = m.server.get_local_endpoint(ec).port();
  m.thread = std::thread([&m] { m.server.run(); });
}

FoxgloveServer::~FoxgloveServer() {
  Impl& m = *impl_;
  asio::post(m.server.get_io_service(), [&m] {
    websocketpp::lib::error_code ec;
    m.server.stop_listening(ec);
    for (auto& [h, session] : m.sessions) m.server.close(h, websocketpp::close::status::going_away, "roadcast-view stopping", ec);
  });
  // The closes get a moment to go out; then the loop stops whatever is left.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  m.server.stop();
  if (m.thread.joinable()) m.thread.join();
}

std::uint16_t FoxgloveServer::port() const { return impl_->port; }

void FoxgloveServer::publish(std::uint32_t channel_id, std::uint64_t receive_ns, std::string payload) {
  Impl& m = *impl_;
  if (m.queued.fetch_add(1) >= Impl::kMaxQueued) {
    m.queued.fetch_sub(1);
    m.count(&ServerStats::messages_skipped);
    return;
  }
  asio::post(m.server.get_io_service(), [&m, channel_id, receive_ns, payload = std::move(payload)] {
    m.send_to_subscribers(channel_id, receive_ns, payload);
    m.queued.fetch_sub(1);
  });
}

void FoxgloveServer::latch(std::uint32_t channel_id, std::uint64_t receive_ns, std::string payload) {
  Impl& m = *impl_;
  asio::post(m.server.get_io_service(), [&m, channel_id, receive_ns, payload = std::move(payload)]() mutable {
    const Impl::Latched& l = m.latched[channel_id] = {receive_ns, std::move(payload)};
    m.send_to_subscribers(channel_id, l.receive_ns, l.payload);
  });
}

bool FoxgloveServer::subscribed(std::uint32_t channel_id) const {
  std::lock_guard lock(impl_->stats_mutex);
  const auto it = impl_->subscribers.find(channel_id);
  return it != impl_->subscribers.end() && it->second > 0;
}

ServerStats FoxgloveServer::stats() const {
  std::lock_guard lock(impl_->stats_mutex);
  return impl_->stats;
}

}  // namespace roadcast::websocket
