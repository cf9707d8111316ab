#include <cmath>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "behavior/confusion_matrix.h"
#include "data/synthetic_scene.h"
#include "inference/behavior_model_loading.h"
#include "inference/learned_behavior_stage.h"
#include "offline/style_accuracy.h"

namespace roadcast::behavior {
namespace {
using inference::BehaviorClassifierModel;
using inference::FeatureScaling;
using inference::LearnedBehaviorStage;

struct StageRun {
  ConfusionMatrix matrix;
  std::int64_t unknown_after_window = 0;
  std::int64_t known_before_window = 0;
};

// The shipped model on a seed none of its training or validation scenes used, frame by frame as
// the service receives them.
TEST(LearnedBehaviorStage, TheShippedModelTellsHeldOutStylesApart) {
  const inference::LoadedBehaviorModel loaded = inference::load_behavior_model(config::BehaviorServiceConfig());
  const int observed = loaded.model.observed_steps();
  for (double density : {15.0, 40.0}) {
    config::SyntheticConfig sc;
    sc.set_seed(7001);
    sc.set_density_per_km_lane(density);
    sc.set_duration_s(20);
    const data::SyntheticScene scene = data::generate_synthetic_scene(sc);
    LearnedBehaviorStage stage(config::BehaviorServiceConfig(), loaded.model, loaded.model_id);
    StageRun run;
    for (std::size_t k = 0; k < scene.scene.frames.size(); ++k) {
      core::Frame frame = scene.scene.frames[k];
      frame.stamp_ns += 1'000'000'000;  // stamps start at 0 in the generator; the service needs none in particular
      const auto r = stage.process("synthetic", frame);
      ASSERT_TRUE(r.output) << "frame " << k;
      ASSERT_EQ(r.output->size(), frame.agents.size());
      for (const AgentLabel& l : (*r.output)) {
        const bool window_full = static_cast<int>(k) >= observed - 1;
        if (!window_full) {
          run.known_before_window += l.label != BehaviorLabel::kUnknown;
          continue;
        }
        run.unknown_after_window += l.label == BehaviorLabel::kUnknown;
        run.matrix.add(offline::label_of_style(scene.styles.at(l.agent_id)), l.label);
      }
    }
    EXPECT_EQ(run.known_before_window, 0) << "nobody is labelled before a full window";
    EXPECT_EQ(run.unknown_after_window, 0) << "every agent seen throughout gets a label";
    EXPECT_GT(run.matrix.weighted_accuracy(), 0.8) << density << " per km and lane";
    EXPECT_GT(run.matrix.count(BehaviorLabel::kNeutral, BehaviorLabel::kNeutral), run.matrix.total() / 4)
        << "NEUTRAL is said when it is most likely";
    EXPECT_EQ(stage.tracked_agents(), scene.scene.frames.back().agents.size());
  }
}

// A bad agent is dropped and counted; the others' labels are those of the run without it.
TEST(LearnedBehaviorStage, ABadAgentLeavesTheOthersLabelsAsTheyWere) {
  const inference::LoadedBehaviorModel loaded = inference::load_behavior_model(config::BehaviorServiceConfig());
  config::SyntheticConfig sc;
  sc.set_agents(30);
  sc.set_duration_s(4);
  const data::SyntheticScene scene = data::generate_synthetic_scene(sc);
  LearnedBehaviorStage clean(config::BehaviorServiceConfig(), loaded.model, loaded.model_id);
  LearnedBehaviorStage hit(config::BehaviorServiceConfig(), loaded.model, loaded.model_id);
  for (std::size_t k = 0; k < scene.scene.frames.size(); ++k) {
    core::Frame a = scene.scene.frames[k], b = a;
    a.stamp_ns += 1'000'000'000;
    b.stamp_ns = a.stamp_ns;
    core::Agent bad = b.agents.front();
    bad.id = 999999;
    bad.x_m = std::numeric_limits<double>::quiet_NaN();
    b.agents.push_back(bad);
    const auto ra = clean.process("s", a), rb = hit.process("s", b);
    ASSERT_TRUE(rb.output);
    EXPECT_FALSE(rb.validation.rejections.empty()) << "the NaN agent is refused and said so";
    ASSERT_EQ(ra.output->size(), rb.output->size());
    for (std::size_t i = 0; i < ra.output->size(); ++i) {
      EXPECT_EQ((*ra.output)[i].agent_id, (*rb.output)[i].agent_id);
      EXPECT_EQ((*ra.output)[i].label, (*rb.output)[i].label);
    }
  }
  // The source restarts (its sequence goes back): its tracks start afresh, no label from before.
  core::Frame restarted = scene.scene.frames.front();
  const auto r = hit.process("s", restarted);
  ASSERT_TRUE(r.output);
  for (const AgentLabel& l : (*r.output)) EXPECT_EQ(l.label, BehaviorLabel::kUnknown);
  EXPECT_EQ(hit.method(), "behavior-synthetic");
}

}  // namespace
}  // namespace roadcast::behavior
