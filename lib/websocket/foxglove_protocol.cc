#include "websocket/foxglove_protocol.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "util/printable.h"

namespace roadcast::websocket {
namespace {

using nlohmann::json;

void put_le(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// A JSON number that is an id: a non-negative integer that fits 32 bits.
std::optional<std::uint32_t> id_of(const json& j, const char* field) {
  const auto it = j.find(field);
  if (it == j.end() || !it->is_number_integer()) return std::nullopt;
  if (it->is_number_unsigned()) {
    const auto v = it->get<std::uint64_t>();
    if (v > 0xffffffffu) return std::nullopt;
    return static_cast<std::uint32_t>(v);
  }
  const auto v = it->get<std::int64_t>();
  if (v < 0 || v > 0xffffffffLL) return std::nullopt;
  return static_cast<std::uint32_t>(v);
}

}  // namespace

std::string server_info_message(const std::string& name, const std::string& session_id) {
  return json{
      {"op", "serverInfo"}, {"name", name}, {"capabilities", json::array()}, {"metadata", json::object()}, {"sessionId", session_id}}
      .dump();
}

std::string advertise_message(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const Channel& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return json{{"op", "advertise"}, {"channels", std::move(list)}}.dump();
}

std::string status_message(StatusLevel level, const std::string& text) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", text}}.dump();
}

std::string message_data(std::uint32_t subscription_id, std::uint64_t receive_ns, std::string_view payload) {
  std::string out;
  out.reserve(13 + payload.size());
  out.push_back(1);
  put_le(out, subscription_id, 4);
  put_le(out, receive_ns, 8);
  out.append(payload);
  return out;
}

FoxgloveSession::FoxgloveSession(std::vector<std::uint32_t> channel_ids, std::size_t max_subscriptions)
    : channel_ids_(std::move(channel_ids)), max_subscriptions_(max_subscriptions) {}

std::optional<std::uint32_t> FoxgloveSession::subscription_of(std::uint32_t channel_id) const {
  const auto it = subscription_of_channel_.find(channel_id);
  if (it == subscription_of_channel_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::string> FoxgloveSession::handle_text(std::string_view text) {
  std::vector<std::string> problems;
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("op") || !j["op"].is_string()) {
    problems.push_back("not a JSON object with a string \"op\"");
  } else if (j["op"] == "subscribe") {
    const auto list = j.find("subscriptions");
    if (list == j.end() || !list->is_array()) problems.push_back("subscribe without a \"subscriptions\" array");
    for (const json& s : list != j.end() && list->is_array() ? *list : json::array()) {
      const auto id = s.is_object() ? id_of(s, "id") : std::nullopt;
      const auto channel = s.is_object() ? id_of(s, "channelId") : std::nullopt;
      if (!id || !channel) {
        problems.push_back("a subscription without an integer id and channelId");
      } else if (std::find(channel_ids_.begin(), channel_ids_.end(), *channel) == channel_ids_.end()) {
        problems.push_back("channel " + std::to_string(*channel) + " is not advertised");
      } else if (channel_of_subscription_.count(*id)) {
        problems.push_back("subscription id " + std::to_string(*id) + " is in use");
      } else if (subscription_of_channel_.count(*channel)) {
        problems.push_back("channel " + std::to_string(*channel) + " is subscribed already");
      } else if (channel_of_subscription_.size() >= max_subscriptions_) {
        problems.push_back("more than " + std::to_string(max_subscriptions_) + " subscriptions");
      } else {
        channel_of_subscription_[*id] = *channel;
        subscription_of_channel_[*channel] = *id;
      }
    }
  } else if (j["op"] == "unsubscribe") {
    const auto list = j.find("subscriptionIds");
    if (list == j.end() || !list->is_array()) problems.push_back("unsubscribe without a \"subscriptionIds\" array");
    for (const json& s : list != j.end() && list->is_array() ? *list : json::array()) {
      const auto id = id_of(json{{"id", s}}, "id");
      const auto it = id ? channel_of_subscription_.find(*id) : channel_of_subscription_.end();
      if (it == channel_of_subscription_.end()) {
        problems.push_back("no subscription " + util::printable(s.dump()));
        continue;
      }
      subscription_of_channel_.erase(it->second);
      channel_of_subscription_.erase(it);
    }
  } else {
    problems.push_back("op " + util::printable(j["op"].get<std::string>()) + " is not supported by this server");
  }
  if (problems.empty()) return std::nullopt;
  refused_ += problems.size();
  // One reply per message, of a bounded size however many elements it refuses.
  std::string text_out = problems.front();
  const std::size_t listed = std::min(problems.size(), kMaxProblemsListed);
  for (std::size_t i = 1; i < listed; ++i) text_out += "; " + problems[i];
  if (problems.size() > listed) text_out += "; and " + std::to_string(problems.size() - listed) + " more";
  return status_message(StatusLevel::kError, text_out);
}

}  // namespace roadcast::websocket
