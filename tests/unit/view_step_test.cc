// roadcast-view's step, without DDS: a hostile source id is refused before any of it is kept (a
// 1 MB id in a 5,000-agent frame, repeated in every entity of a SceneUpdate, was gigabytes of JSON).
#include <gtest/gtest.h>

#include "steps/view_step.h"

namespace roadcast::steps {
namespace {

::roadcast_msgs::msg::AgentFrame frame(const std::string& source_id, std::uint64_t sequence, std::size_t agents) {
  ::roadcast_msgs::msg::AgentFrame f;
  f.source_id(source_id);
  f.stamp_ns(1'000'000'000 + static_cast<std::int64_t>(sequence) * 100'000'000);
  f.sequence_number(sequence);
  for (std::size_t i = 0; i < agents; ++i) {
    ::roadcast_msgs::msg::Agent a;
    a.id(i + 1);
    a.x_m(10.0 * static_cast<double>(i));
    a.length_m(4.5);
    a.width_m(1.8);
    f.agents().push_back(a);
  }
  return f;
}

TEST(ViewStep, ASourceIdLongerThanTheServicesTakeIsRefusedOnEveryTopicAndNothingOfItKept) {
  std::int64_t now_ns = 1;
  view::AssemblyLimits limits;
  limits.max_wait_ns = 1;  // a frame is shown at once
  ViewStep step(limits, 64, [&] { return now_ns; });
  const std::string hostile(200'000, 'h');
  EXPECT_TRUE(step.process(frame(hostile, 0, 500)).empty());
  ::roadcast_msgs::msg::TrafficGraph g;
  g.source_id(hostile);
  EXPECT_TRUE(step.process(g).empty());
  ::roadcast_msgs::msg::TrajectoryForecast t;
  t.source_id(hostile);
  EXPECT_TRUE(step.process(t).empty());
  ::roadcast_msgs::msg::BehaviorForecast b;
  b.source_id(hostile);
  EXPECT_TRUE(step.process(b).empty());
  now_ns += 1'000'000'000;
  EXPECT_TRUE(step.expire().empty()) << "nothing of the hostile source waits to be shown";
  EXPECT_EQ(step.counts().samples_refused, 4u);
  EXPECT_EQ(step.counts().frames_shown, 0u);

  // At the limit is legal, and shown (at once: its source sends nothing else).
  const std::string longest(64, 'l');
  std::vector<std::string> scenes = step.process(frame(longest, 0, 3));
  now_ns += 1'000'000'000;
  for (std::string& s : step.expire()) scenes.push_back(std::move(s));
  ASSERT_EQ(scenes.size(), 1u);
  EXPECT_NE(scenes[0].find(longest + "/agent/3"), std::string::npos);
  EXPECT_EQ(step.counts().samples_refused, 4u);
}

}  // namespace
}  // namespace roadcast::steps
