// The Foxglove WebSocket protocol's server side of a connection: the messages as the
// specification lays them out, and a client's subscribe / unsubscribe checked before they apply.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "websocket/foxglove_protocol.h"
#include "websocket/request_origin.h"

namespace roadcast::websocket {
namespace {

using nlohmann::json;

TEST(FoxgloveProtocol, MessageDataIsOpcodeOneThenLittleEndianIdsThenThePayload) {
  const std::string m = message_data(0x01020304u, 0x1122334455667788ull, "{}");
  ASSERT_EQ(m.size(), 1u + 4u + 8u + 2u);
  EXPECT_EQ(m[0], 1);
  EXPECT_EQ(static_cast<unsigned char>(m[1]), 0x04);
  EXPECT_EQ(static_cast<unsigned char>(m[4]), 0x01);
  EXPECT_EQ(static_cast<unsigned char>(m[5]), 0x88);
  EXPECT_EQ(static_cast<unsigned char>(m[12]), 0x11);
  EXPECT_EQ(m.substr(13), "{}");
}

TEST(FoxgloveProtocol, ServerInfoAndAdvertiseCarryTheFieldsOfTheSpecification) {
  const json info = json::parse(server_info_message("roadcast-view", "42"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_TRUE(info["capabilities"].is_array());
  EXPECT_EQ(info["sessionId"], "42");
  const json ad = json::parse(advertise_message({{7, "/roadcast/scene", "json", "foxglove.SceneUpdate", "{}", "jsonschema"}}));
  EXPECT_EQ(ad["op"], "advertise");
  EXPECT_EQ(ad["channels"][0]["id"], 7);
  EXPECT_EQ(ad["channels"][0]["schemaName"], "foxglove.SceneUpdate");
  EXPECT_EQ(ad["channels"][0]["schemaEncoding"], "jsonschema");
}

TEST(FoxgloveProtocol, SubscriptionsApplyEachOnItsOwnAndWhatIsRefusedIsAnsweredAndCounted) {
  FoxgloveSession s({1, 2}, 2);
  EXPECT_FALSE(s.handle_text(R"({"op":"subscribe","subscriptions":[{"id":10,"channelId":1}]})"));
  EXPECT_EQ(s.subscription_of(1), 10u);
  // One good, one for a channel not advertised, one reusing an id: the good one applies.
  const auto reply =
      s.handle_text(R"({"op":"subscribe","subscriptions":[{"id":11,"channelId":2},{"id":12,"channelId":9},{"id":10,"channelId":2}]})");
  ASSERT_TRUE(reply);
  const json r = json::parse(*reply);
  EXPECT_EQ(r["op"], "status");
  EXPECT_EQ(r["level"], 2);
  EXPECT_NE(r["message"].get<std::string>().find("channel 9 is not advertised"), std::string::npos);
  EXPECT_EQ(s.subscription_of(2), 11u);
  EXPECT_EQ(s.refused(), 2u);
  EXPECT_FALSE(s.handle_text(R"({"op":"unsubscribe","subscriptionIds":[10]})"));
  EXPECT_FALSE(s.subscription_of(1));
  EXPECT_TRUE(s.handle_text(R"({"op":"unsubscribe","subscriptionIds":[10]})"));  // gone already
}

TEST(FoxgloveProtocol, OneBoundedReplyHoweverManyElementsAreRefused) {
  FoxgloveSession s({1}, 1);
  std::string many = R"({"op":"subscribe","subscriptions":[)";
  for (int i = 0; i < 10000; ++i) many += i ? ",0" : "0";
  const auto reply = s.handle_text(many + "]}");
  ASSERT_TRUE(reply);
  EXPECT_LT(reply->size(), 1024u);
  EXPECT_NE(json::parse(*reply)["message"].get<std::string>().find("; and 9996 more"), std::string::npos) << *reply;
  EXPECT_EQ(s.refused(), 10000u);
  // What the client wrote comes back cut short and escaped.
  const auto op = s.handle_text(R"({"op":")" + std::string(100000, 'a') + R"(\u001b[2J"})");
  ASSERT_TRUE(op);
  EXPECT_LT(op->size(), 300u);
  EXPECT_NE(op->find("...(100004 bytes)"), std::string::npos) << *op;
}

TEST(RequestOrigin, OtherSitesAndReboundNamesAreRefusedTheOwnPageAndProgramsServed) {
  const OriginPolicy policy;
  EXPECT_FALSE(request_refusal(policy, "127.0.0.1:8765", ""));  // a program: no Origin
  EXPECT_FALSE(request_refusal(policy, "127.0.0.1:8765", "http://127.0.0.1:8765"));
  EXPECT_FALSE(request_refusal(policy, "localhost:8765", "http://localhost:8765"));
  EXPECT_FALSE(request_refusal(policy, "[::1]:8765", "http://[::1]:8765"));
  EXPECT_FALSE(request_refusal(policy, "10.0.0.5:8765", "https://app.foxglove.dev"));
  EXPECT_FALSE(request_refusal(policy, "127.0.0.1:8765", "HTTPS://APP.FOXGLOVE.DEV"));
  const auto other_site = request_refusal(policy, "127.0.0.1:8765", "http://evil.example");
  ASSERT_TRUE(other_site);
  EXPECT_NE(other_site->find("Origin http://evil.example is not"), std::string::npos) << *other_site;
  EXPECT_TRUE(request_refusal(policy, "127.0.0.1:8765", "http://127.0.0.1:9999"));  // another local page
  const auto rebound = request_refusal(policy, "evil.example:8765", "http://evil.example:8765");
  ASSERT_TRUE(rebound);
  EXPECT_NE(rebound->find("Host evil.example:8765 is not"), std::string::npos) << *rebound;
  EXPECT_TRUE(request_refusal(policy, "127.0.0.1.evil.example", ""));
  EXPECT_TRUE(request_refusal(policy, "1.2.3:80", ""));
  EXPECT_TRUE(request_refusal(policy, "", ""));
  OriginPolicy named;
  named.allowed_hosts = {"viewer.vehicle"};
  named.allowed_origins = {"http://dash.vehicle:3000"};
  EXPECT_FALSE(request_refusal(named, "Viewer.Vehicle:8765", "http://viewer.vehicle:8765"));
  EXPECT_FALSE(request_refusal(named, "127.0.0.1:8765", "http://dash.vehicle:3000"));
  EXPECT_TRUE(request_refusal(named, "127.0.0.1:8765", "https://app.foxglove.dev"));  // replaced, not added to
  named.allowed_origins = {"*"};
  EXPECT_FALSE(request_refusal(named, "127.0.0.1:8765", "http://anything.example"));
}

TEST(FoxgloveProtocol, HostileClientTextChangesNothing) {
  FoxgloveSession s({1}, 1);
  for (const char* text : {"", "not json", "[]", R"({"op":5})", R"({"op":"subscribe"})", R"({"op":"subscribe","subscriptions":[5]})",
                           R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})",
                           R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})",
                           R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1}]})", R"({"op":"setParameters"})",
                           R"({"op":"unsubscribe","subscriptionIds":"x"})"}) {
    EXPECT_TRUE(s.handle_text(text)) << text;
  }
  EXPECT_EQ(s.subscriptions(), 0u);
  // At the limit, a further subscription is refused.
  FoxgloveSession one({1, 2}, 1);
  EXPECT_FALSE(one.handle_text(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})"));
  EXPECT_TRUE(one.handle_text(R"({"op":"subscribe","subscriptions":[{"id":2,"channelId":2}]})"));
  EXPECT_EQ(one.subscriptions(), 1u);
}

}  // namespace
}  // namespace roadcast::websocket
