// The Foxglove WebSocket protocol's server side of a connection: the messages as the
// specification lays them out, and a client's subscribe / unsubscribe checked before they apply.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "websocket/foxglove_protocol.h"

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
