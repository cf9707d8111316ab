#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "forecast_service_config.pb.h"
#include "graph_service_config.pb.h"
#include "runtime/text_proto.h"

#include "core/read_report.h"
#include "data/synthetic_scene.h"
#include "inspect/dataset_inspector.h"
#include "inspect/distribution.h"
#include "inspect/report_table.h"

namespace roadcast::inspect {
namespace {

config::InspectConfig small() {
  config::InspectConfig c;
  c.mutable_synthetic()->set_agents(60);
  c.mutable_synthetic()->set_duration_s(30);
  c.mutable_synthetic()->set_warmup_s(10);
  return c;
}

TEST(Distribution, Summaries) {
  const report::Distribution d = summarize({5, 1, 3, 2, 4});
  EXPECT_EQ(d.min(), 1);
  EXPECT_EQ(d.max(), 5);
  EXPECT_EQ(d.median(), 3);
  EXPECT_EQ(d.mean(), 3);
  EXPECT_EQ(d.p99(), 5);
  EXPECT_EQ(summarize({}).max(), 0);
  EXPECT_EQ(summarize({1, 2}).median(), 1.5);
}

TEST(Inspect, SyntheticReportIsConsistent) {
  const config::InspectConfig c = small();
  const report::DatasetReport r = inspect_synthetic(c);
  EXPECT_EQ(r.frames(), 300);
  EXPECT_EQ(r.agents(), 60);
  EXPECT_DOUBLE_EQ(r.agents_per_frame().mean(), 60.0);
  EXPECT_NEAR(r.step_s(), 0.1, 1e-12);
  std::int64_t labelled = 0;
  for (const auto& [label, n] : r.behavior_labels()) labelled += n;
  ASSERT_EQ(r.synthetic_accuracy_size(), 2);
  EXPECT_EQ(labelled, r.synthetic_accuracy(0).samples());
  for (const auto& a : r.synthetic_accuracy()) {
    std::int64_t sum = 0;
    for (const auto n : a.confusion()) sum += n;
    EXPECT_EQ(sum, a.samples());
    EXPECT_GE(a.weighted_accuracy(), 0.0);
    EXPECT_LE(a.weighted_accuracy(), 1.0);
    EXPECT_LE(a.lambda2(), a.lambda1());
  }
  EXPECT_EQ(r.synthetic_accuracy(0).variant(), "DISTINCT_NEIGHBOURS");
  report::InspectReport all;
  *all.add_datasets() = r;
  const std::string table = format_report_table(all);
  EXPECT_NE(table.find("weighted accuracy DISTINCT_NEIGHBOURS"), std::string::npos);
  EXPECT_NE(table.find("agents per frame"), std::string::npos);
}

TEST(Inspect, ScenesReportCountsAndRejections) {
  config::InspectConfig c = small();
  const data::SyntheticScene s = data::generate_synthetic_scene(c.synthetic());
  core::ReadReport read;
  read.error("f.txt", 3, "bad");
  read.rejected.add(core::RejectReason::kDuplicateId, 2);
  const report::DatasetReport r = inspect_scenes("memory", "synthetic", {s.scene, s.scene}, read, c);
  EXPECT_EQ(r.scenes(), 2);
  EXPECT_EQ(r.frames(), 600);
  EXPECT_EQ(r.agents(), 120) << "agents are counted per scene";
  EXPECT_EQ(r.read_errors(), 1);
  EXPECT_EQ(r.rejected_by_reason().at("duplicate_id"), 2);
  EXPECT_EQ(r.first_read_errors(0), "f.txt:3: bad");
  EXPECT_GT(r.graph_and_spectrum_us_per_frame().median(), 0.0);
}

template <typename Config>
void expect_shipped_defaults(const std::string& file) {
  Config shipped;
  runtime::load_text_proto(std::string(ROADCAST_SOURCE_DIR) + "/deploy/config/" + file, shipped);
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equivalent(shipped, Config()))
      << "deploy/config/" << file << " must list the schema's defaults";
}

TEST(ShippedConfigs, ServiceConfigsStateTheDefaults) {
  expect_shipped_defaults<config::GraphServiceConfig>("graph.pbtxt");
  expect_shipped_defaults<config::TrajectoryServiceConfig>("trajectory.pbtxt");
  expect_shipped_defaults<config::SpectralServiceConfig>("spectral.pbtxt");
  expect_shipped_defaults<config::BehaviorServiceConfig>("behavior.pbtxt");
}

TEST(Inspect, ShippedConfigStatesTheDefaults) {
  config::InspectConfig shipped;
  runtime::load_text_proto(std::string(ROADCAST_SOURCE_DIR) + "/deploy/config/inspect.pbtxt", shipped);
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equivalent(shipped, config::InspectConfig()))
      << "deploy/config/inspect.pbtxt must list the schema's defaults";
  EXPECT_TRUE(shipped.has_synthetic()) << "and spell them out";
}

}  // namespace
}  // namespace roadcast::inspect
