// roadcast-view's SceneUpdate of one frame: an entity per agent (box coloured by label, a line
// strip per mode, the most likely mode's 2σ ellipses), one for the frame and its DGG's edges,
// deletions of the agents gone; what cannot be drawn left out; the wire text always whole.
#include <gtest/gtest.h>

#include "view/scene_update.h"
#include <nlohmann/json.hpp>

namespace roadcast::view {
namespace {

TEST(SceneUpdate, EveryAgentItsBoxPathsAndEllipsesAndTheGraphItsLines) {
  ViewFrame f;
  f.source_id = "s";
  f.frame.stamp_ns = 1'700'000'000'500'000'000LL;
  for (core::AgentId id : {1u, 2u}) {
    core::Agent a;
    a.id = id;
    a.x_m = 10.0 * static_cast<double>(id);
    a.length_m = 4;
    a.width_m = 2;
    f.frame.agents.push_back(a);
  }
  f.edges = {{1, 2}, {1, 99}};
  f.has_graph = true;
  f.vanished = {7};
  f.step_ns = 100'000'000;
  forecast::AgentForecast fc;
  fc.id = 1;
  for (double p : {0.7, 0.3}) {
    forecast::TrajectoryMode m;
    m.probability = p;
    m.steps = forecast::GaussianSteps(30);
    for (std::size_t s = 0; s < 30; ++s) m.steps.set(s, {10.0 + static_cast<double>(s), 0, 1.0, 0.5, 0.0});
    fc.modes.push_back(m);
  }
  f.forecasts = {fc};
  f.labels = {{1, behavior::BehaviorLabel::kOverspeeding}};
  const auto u = nlohmann::json::parse(scene_update(f));
  ASSERT_EQ(u["entities"].size(), 3u);
  const auto& a1 = u["entities"][0];
  EXPECT_EQ(a1["id"], "s/agent/1");
  EXPECT_EQ(a1["timestamp"]["sec"], 1'700'000'000);
  EXPECT_EQ(a1["timestamp"]["nsec"], 500'000'000);
  EXPECT_DOUBLE_EQ(a1["cubes"][0]["size"]["x"].get<double>(), 4.0);
  EXPECT_GT(a1["cubes"][0]["color"]["r"].get<double>(), 0.8);  // overspeeding: red
  ASSERT_EQ(a1["lines"].size(), 2u + 3u);                      // two modes, three ellipses
  EXPECT_EQ(a1["lines"][0]["points"].size(), 31u);
  EXPECT_DOUBLE_EQ(a1["lines"][0]["points"][30]["x"].get<double>(), 39.0);
  const auto& ellipse_1s = a1["lines"][2];
  EXPECT_EQ(ellipse_1s["type"], 1);
  // 2σ along x at step 10 (1 s): mean 19, sigma 1.
  EXPECT_DOUBLE_EQ(ellipse_1s["points"][0]["x"].get<double>(), 21.0);
  EXPECT_TRUE(u["entities"][1]["lines"].empty());  // agent 2 has no forecast
  const auto& graph = u["entities"][2];
  EXPECT_EQ(graph["id"], "s/frame");
  EXPECT_EQ(graph["lines"][0]["points"].size(), 2u);  // the edge to an unknown agent is left out
  EXPECT_EQ(graph["metadata"][3]["key"], "agents");
  EXPECT_EQ(graph["metadata"][3]["value"], "2");
  EXPECT_EQ(graph["metadata"][4]["value"], "2 edges");
  ASSERT_EQ(u["deletions"].size(), 1u);
  EXPECT_EQ(u["deletions"][0]["id"], "s/agent/7");
  EXPECT_EQ(u["deletions"][0]["type"], 0);  // by id
}

ViewFrame one_agent_with(forecast::TrajectoryMode m) {
  ViewFrame f;
  f.source_id = "s";
  f.frame.stamp_ns = -5;  // before 1970: Foxglove's time is unsigned
  f.frame.agents.push_back(core::Agent{});
  f.step_ns = 100'000'000;
  forecast::AgentForecast fc;
  fc.modes = {std::move(m)};
  f.forecasts = {fc};
  return f;
}

TEST(SceneUpdate, AModeThatCannotBeDrawnIsLeftOutAndStampsBefore1970ShowAsZero) {
  forecast::TrajectoryMode m;
  m.probability = 1;
  m.steps = forecast::GaussianSteps(30);
  for (std::size_t s = 0; s < 30; ++s) m.steps.set(s, {1.0, 0, 1.0, 1.0, 0.0});
  EXPECT_EQ(nlohmann::json::parse(scene_update(one_agent_with(m)))["entities"][0]["lines"].size(), 4u);
  m.steps.set(29, {std::nan(""), 0, 1.0, 1.0, 0.0});
  const std::string text = scene_update(one_agent_with(m));
  const auto u = nlohmann::json::parse(text);
  EXPECT_TRUE(u["entities"][0]["lines"].empty());
  EXPECT_EQ(u["entities"][0]["timestamp"]["sec"], 0);
  EXPECT_EQ(u["entities"][0]["timestamp"]["nsec"], 0);
  EXPECT_EQ(text.find("null"), std::string::npos);
}

TEST(SceneUpdate, ASourceIdThatIsNotUtf8IsSentWithReplacementCharacters) {
  ViewFrame f;
  f.source_id = std::string("bad\xff\xfeid");
  const std::string text = scene_update(f);
  EXPECT_NE(text.find("bad\xef\xbf\xbd"), std::string::npos);  // U+FFFD in UTF-8
  EXPECT_EQ(nlohmann::json::parse(text)["entities"][0]["id"].get<std::string>().rfind("bad", 0), 0u);
}

}  // namespace
}  // namespace roadcast::view
