#include <map>
#include <unistd.h>

#include <gtest/gtest.h>

#include "loadtest/benchmark_results.h"
#include "loadtest/frame_arrivals.h"
#include "loadtest/frame_timeline.h"
#include "loadtest/latency_summary.h"
#include "loadtest/load_matrix.h"
#include "loadtest/load_targets.h"
#include "loadtest/loadtest_markdown.h"
#include "loadtest/process_usage.h"
#include "util/percentile.h"

namespace roadcast::loadtest {
namespace {

TEST(LatencySummary, NearestRankPercentiles) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  const report::LatencySummary s = summarize_latency(v);
  EXPECT_EQ(s.samples(), 100u);
  EXPECT_EQ(s.p50_ms(), 50);
  EXPECT_EQ(s.p90_ms(), 90);
  EXPECT_EQ(s.p99_ms(), 99);
  EXPECT_EQ(s.max_ms(), 100);
  EXPECT_EQ(summarize_latency({}).p99_ms(), 0);
  std::vector<double> one = {7};
  EXPECT_EQ(util::nearest_rank(one, 0.01), 7);
}

TEST(FrameArrivals, AFrameIsWholeWhenEveryShardArrivedAndLatencyIsTheLastPart) {
  FrameArrivals a("rc/trajectory_forecast");
  const std::int64_t ms = 1'000'000;
  for (std::uint64_t seq = 0; seq < 10; ++seq) {
    const std::int64_t stamp = static_cast<std::int64_t>(seq) * 100 * ms;
    a.record(seq, stamp, stamp + 3 * ms, 2, 1000);
    if (seq != 4) a.record(seq, stamp, stamp + (seq < 5 ? 5 : 9) * ms, 2, 1000);  // frame 4 lost its second part
  }
  a.record(2, 200 * ms, 210 * ms, 2, 1000);  // a third part of a two-part frame
  EXPECT_EQ(a.duplicates(), 1u);
  EXPECT_FALSE(a.whole(4));
  EXPECT_TRUE(a.whole(5));
  const report::TopicLoad t = a.score(1, 9, 0.9);
  EXPECT_EQ(t.expected(), 9u);
  EXPECT_EQ(t.received(), 8u);
  EXPECT_EQ(t.missing(), 1u);
  EXPECT_NEAR(t.throughput_hz(), 8 / 0.9, 1e-9);
  EXPECT_EQ(t.latency().p50_ms(), 9);  // 1, 2, 3 at 5 ms; 5..9 at 9 ms: the median (4th of 8) is 9
  EXPECT_EQ(t.latency().max_ms(), 9);
  EXPECT_EQ(t.first_half_p50_ms(), 5) << "frames 1, 2, 3, 5";
  EXPECT_EQ(t.second_half_p50_ms(), 9) << "frames 6..9: a growing latency shows";
  EXPECT_EQ(t.payload_bytes_p50(), 2000u) << "both parts";
  EXPECT_EQ(a.first_received_from(250 * ms), 3u);
  EXPECT_EQ(a.received_of(3), 305 * ms);
  // From another topic's arrivals instead of the stamps: 1 ms after the origin got frame 6.
  FrameArrivals origin("rc/agents");
  origin.record(6, 0, 608 * ms, 1, 100);
  const report::TopicLoad from_origin = a.score(6, 6, 0.1, &origin);
  EXPECT_EQ(from_origin.latency().samples(), 1u);
  EXPECT_EQ(from_origin.latency().p50_ms(), 1);
  EXPECT_EQ(a.last(), 9u);
  EXPECT_EQ(a.score(20, 30, 1).received(), 0u) << "frames never sent";
}

TEST(FrameTimeline, ALinePerFrameWithEachTopicsWholeArrivalAfterTheStamp) {
  const std::int64_t ms = 1'000'000;
  FrameArrivals agents("rc/agents"), forecast("rc/trajectory_forecast");
  for (std::uint64_t seq = 0; seq < 4; ++seq) {
    const std::int64_t stamp = 1'000 * ms + static_cast<std::int64_t>(seq) * 100 * ms;
    if (seq != 2) agents.record(seq, stamp, stamp + ms / 2, 1, 100);  // the load test missed input frame 2
    forecast.record(seq, stamp, stamp + 4 * ms, 2, 1000);
    if (seq != 1) forecast.record(seq, stamp, stamp + 7 * ms + 250'000, 2, 1000);  // frame 1 lost a part
  }
  EXPECT_EQ(frame_timeline_csv({&agents, &forecast}, 1, 3),
            "sequence,stamp_ns,rc/agents_ms,rc/trajectory_forecast_ms\n"
            "1,1100000000,0.500,\n"
            "2,1200000000,,7.250\n"
            "3,1300000000,0.500,7.250\n");
  EXPECT_EQ(frame_timeline_csv({&agents}, 5, 9), "sequence,stamp_ns,rc/agents_ms\n") << "frames never sent: no lines";
}

TEST(ProcessUsage, ParsesStatAndStatusAndReadsItself) {
  const std::string stat = "4242 (roadcast (x) svc) S 1 2 3 4 5 6 7 8 9 10 150 50 0 0 20 0";
  const std::string status = "Name:\tx\nVmHWM:\t  20480 kB\nVmRSS:\t  10240 kB\n";
  const auto u = parse_process_usage(stat, status, 100);
  ASSERT_TRUE(u);
  EXPECT_DOUBLE_EQ(u->cpu_s, 2.0) << "(150 + 50) ticks at 100 per second";
  EXPECT_DOUBLE_EQ(u->rss_mb, 10.0);
  EXPECT_DOUBLE_EQ(u->peak_rss_mb, 20.0);
  EXPECT_FALSE(parse_process_usage("garbage", status, 100));
  EXPECT_FALSE(parse_process_usage(stat, "Name: x\n", 100));
  const auto self = read_process_usage(getpid());
  ASSERT_TRUE(self);
  EXPECT_GT(self->peak_rss_mb, 0.5);
  EXPECT_GE(self->peak_rss_mb, self->rss_mb);
  EXPECT_FALSE(read_process_usage(-5));
}

TEST(BenchmarkResults, MediansInMillisecondsAndBadInputRefused) {
  const std::string json = R"({"context": {}, "benchmarks": [
    {"name": "Stream1PerFrame/270_mean", "run_name": "Stream1PerFrame/270", "aggregate_name": "mean", "real_time": 5000, "time_unit": "us"},
    {"name": "Stream1PerFrame/270_median", "run_name": "Stream1PerFrame/270", "aggregate_name": "median", "real_time": 4000, "time_unit": "us"},
    {"name": "G_median", "run_name": "G", "aggregate_name": "median", "real_time": 300000, "time_unit": "ns"}]})";
  const auto m = benchmark_medians(json);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].name(), "Stream1PerFrame/270");
  EXPECT_DOUBLE_EQ(m[0].median_ms(), 4.0);
  EXPECT_DOUBLE_EQ(m[1].median_ms(), 0.3);
  EXPECT_THROW(benchmark_medians("not json"), std::runtime_error);
  EXPECT_THROW(benchmark_medians(R"({"benchmarks": [{"aggregate_name": "median", "time_unit": "weeks", "real_time": 1}]})"),
               std::runtime_error);
}

TEST(BenchmarkResults, TrainingSpeedsComparedAtTheSameBatch) {
  std::vector<report::BenchmarkFigure> ours(3);
  ours[0].set_name("Stream1TrainStep/64");
  ours[0].set_items_per_second(6000);
  ours[1].set_name("Stream1TrainStep/1024");
  ours[1].set_items_per_second(9000);
  ours[2].set_name("Stream1PerFrame/270");
  const std::string pytorch = R"({"torch": "1.13.1", "results": [
    {"name": "pytorch stream 1 float32 1 thread batch 64", "stream": 1, "batch": 64, "sequences_per_s": 3000},
    {"name": "pytorch stream 1 float32 1 thread batch 1024", "stream": 1, "batch": 1024, "sequences_per_s": 18000},
    {"name": "pytorch stream 1 float32 1 thread batch 256", "stream": 1, "batch": 256, "sequences_per_s": 5000}]})";
  const auto t = training_speeds(ours, pytorch);
  ASSERT_EQ(t.size(), 5u) << "RoadCast at two batches, PyTorch at three";
  EXPECT_EQ(t[0].batch(), 64u);
  EXPECT_EQ(t[1].batch(), 1024u);
  EXPECT_DOUBLE_EQ(t[2].ratio_to_roadcast(), 0.5) << "against RoadCast at batch 64";
  EXPECT_DOUBLE_EQ(t[3].ratio_to_roadcast(), 2.0) << "against RoadCast at batch 1024";
  EXPECT_DOUBLE_EQ(t[4].ratio_to_roadcast(), 0.0) << "no RoadCast figure at batch 256: no ratio";
  EXPECT_THROW(training_speeds(ours, "[]"), std::runtime_error);
}

TEST(LoadMatrix, DefaultsAndLyftCases) {
  const auto no_lyft = load_matrix({}, "");
  ASSERT_EQ(no_lyft.size(), 16u) << "4 agent counts x (10 Hz with 1 and 2 workers, 20 Hz, flat out)";
  EXPECT_EQ(no_lyft[0].name, "synthetic 50 agents @ 10 Hz");
  EXPECT_EQ(no_lyft[1].name, "synthetic 50 agents @ 10 Hz, 2 trajectory workers");
  EXPECT_EQ(no_lyft[1].trajectory_workers, 2u);
  EXPECT_EQ(no_lyft[3].name, "synthetic 50 agents @ flat out");
  const auto with = load_matrix({}, "/data/lyft");
  ASSERT_EQ(with.size(), 24u) << "and 4 Lyft rates x 1, 2 workers";
  EXPECT_EQ(with.back().name, lyft_case_name(0, 2));
  EXPECT_EQ(with.back().trajectory_workers, 2u);
  EXPECT_FALSE(with.back().synthetic);
}

TEST(LoadMatrix, SecuredCasesRunBesideTheUnsecuredOnesWithAFloorOfTheirOwn) {
  config::LoadTestConfig c;
  c.add_agent_counts(270);
  c.add_rates_hz(10);
  c.add_synthetic_trajectory_workers(1);
  c.add_lyft_rates_hz(200);
  c.add_lyft_trajectory_workers(1);
  c.add_secured_agent_counts(270);
  c.add_secured_lyft_rates_hz(200);
  const auto cases = load_matrix(c, "/data/lyft");
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[1].name, "synthetic 270 agents @ 10 Hz, secured");
  EXPECT_EQ(cases[3].name, "lyft @ 200 Hz, 1 trajectory worker, secured");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(cases[i].secured, i % 2 == 1) << cases[i].name;
    EXPECT_EQ(cases[i].trajectory_workers, 1u);
  }
  EXPECT_NE(cases[0].scene_key, cases[1].scene_key) << "the secured bare hop is measured on its own";
  EXPECT_EQ(cases[0].duration_s, cases[1].duration_s) << "scored alike";
  EXPECT_EQ(load_matrix(c, "").size(), 2u) << "no Lyft scene, no secured Lyft case";
}

TEST(LoadMatrix, CasesAtARateAreStretchedToScoreEnoughFramesAndMustFitTheirTimeout) {
  config::LoadTestConfig c;
  c.set_case_duration_s(8);
  c.set_min_scored_frames(300);
  const auto cases = load_matrix(c, "/data/lyft");
  std::map<double, double> duration_at_rate;
  for (const auto& spec : cases) duration_at_rate[spec.rate_hz] = spec.duration_s;
  EXPECT_DOUBLE_EQ(duration_at_rate.at(10), 30.0) << "300 frames at 10 Hz";
  EXPECT_DOUBLE_EQ(duration_at_rate.at(20), 15.0);
  EXPECT_DOUBLE_EQ(duration_at_rate.at(200), 8.0) << "case_duration_s is longer than 1.5 s of frames";
  EXPECT_DOUBLE_EQ(duration_at_rate.at(0), 8.0) << "flat out has no rate to stretch by";
  EXPECT_NO_THROW(check_case_timeouts(cases, c)) << "2.5 + 30 + 3 s within the default 60 s";
  c.set_min_scored_frames(600);  // 60 s at 10 Hz
  try {
    check_case_timeouts(load_matrix(c, ""), c);
    ADD_FAILURE() << "a 10 Hz case of 65.5 s under a 60 s timeout";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("synthetic 50 agents @ 10 Hz\" needs 65.5 s"), std::string::npos) << e.what();
  }
}

report::LoadCase passing_case(const std::string& name, double rate_hz, double p99_ms) {
  report::LoadCase c;
  c.set_name(name);
  c.set_scene(name.rfind("synthetic", 0) == 0 ? "synthetic" : "lyft.csv");
  c.set_rate_hz(rate_hz);
  c.set_trajectory_workers(1);
  c.set_agents_mean(270);
  c.set_completed(true);
  for (const char* topic : {"rc/agents", "rc/graph", "rc/trajectory_forecast", "rc/spectrum_forecast", "rc/behavior"}) {
    report::TopicLoad& t = *c.add_topics();
    t.set_topic(topic);
    t.set_expected(80);
    t.set_received(80);
    t.set_throughput_hz(rate_hz);
    t.set_first_half_p50_ms(2);
    t.set_second_half_p50_ms(2.5);
    t.mutable_latency()->set_samples(80);
    t.mutable_latency()->set_p50_ms(p99_ms / 2);
    t.mutable_latency()->set_p99_ms(p99_ms);
  }
  for (const char* service : {"roadcast-graph", "roadcast-trajectory", "roadcast-trajectory#2", "roadcast-spectral", "roadcast-behavior"}) {
    report::ServiceLoad& s = *c.add_services();
    s.set_service(service);
    s.set_peak_rss_mb(50);
    s.set_rss_growth_mb(1);
    s.set_processing_p50_ms(std::string(service) == "roadcast-trajectory#2" ? 3 : 2);
    s.set_processing_p99_ms(4);
    report::FloorHop& f = *c.add_floor();
    f.set_topic(c.topics(static_cast<int>(c.floor_size()) - 1).topic());
    f.mutable_latency()->set_p50_ms(0.5);
  }
  return c;
}

TEST(LoadTargets, MetMissedAndNotRun) {
  report::LoadTestReport r;
  *r.add_cases() = passing_case(synthetic_case_name(270, 10), 10, 8);
  *r.add_cases() = passing_case(lyft_case_name(200, 1), 200, 4);
  report::BenchmarkFigure& b = *r.add_benchmarks();
  b.set_name("Stream1PerFrame/270");
  b.set_median_ms(4);
  auto targets = check_targets(r);
  ASSERT_EQ(targets.size(), 10u);
  EXPECT_TRUE(targets[0].met()) << targets[0].measured();
  EXPECT_TRUE(targets[1].met()) << "8 ms < 20 ms";
  EXPECT_TRUE(targets[2].met());
  EXPECT_FALSE(targets[3].measured_in_run()) << "no two-worker 270-agent case";
  EXPECT_TRUE(targets[6].met()) << targets[6].measured();
  EXPECT_FALSE(targets[7].measured_in_run()) << "no two-worker Lyft case";
  EXPECT_FALSE(targets[8].measured_in_run()) << "no graph benchmark";
  EXPECT_FALSE(targets[9].met());
  EXPECT_NE(targets[9].measured().find("2.00x"), std::string::npos) << targets[9].measured();

  EXPECT_TRUE(targets[9].why().empty()) << "no model arithmetic given";
  r.set_stream1_mflop_per_agent(1.0);
  EXPECT_NE(check_targets(r)[9].why().find("270 MFLOP per frame at 270 agents, done at 68 GFLOP/s"), std::string::npos)
      << check_targets(r)[9].why();

  r.mutable_cases(0)->mutable_topics(2)->mutable_latency()->set_p99_ms(12);
  r.mutable_cases(0)->mutable_topics(4)->set_missing(3);
  r.mutable_cases(1)->mutable_topics(3)->set_second_half_p50_ms(40);  // the spectral queue grows
  targets = check_targets(r);
  EXPECT_FALSE(targets[0].met());
  // rc/agents + rc/trajectory_forecast hops, the slower of the two trajectory workers.
  EXPECT_NE(targets[0].why().find("the bare hops take 1.00 ms and the stages compute 3.00 ms"), std::string::npos) << targets[0].why();
  EXPECT_FALSE(targets[2].met()) << "3 behavior frames lost";
  EXPECT_FALSE(targets[6].met()) << targets[6].measured();
  EXPECT_NE(targets[6].measured().find("latency growing"), std::string::npos);

  r.clear_targets();
  for (const auto& t : targets) *r.add_targets() = t;
  r.set_build_target("-march=x86-64-v3");
  const std::string md = loadtest_markdown(r);
  EXPECT_NE(md.find("| 270 agents @ 10 Hz: no drops | 3 frames lost | **no** |"), std::string::npos) << md;
  EXPECT_NE(md.find("- Build: `-march=x86-64-v3`"), std::string::npos) << "the speed figures name the instruction set they ran on";
  const std::string svg = latency_plot(r, 10);
  EXPECT_NE(svg.find("rc/trajectory_forecast p99"), std::string::npos);
}

TEST(LoadtestMarkdown, EachSecuredCaseStandsBesideItsUnsecuredTwinAndOutOfTheOtherTables) {
  report::LoadTestReport r;
  *r.add_cases() = passing_case(synthetic_case_name(270, 10), 10, 8);
  report::LoadCase secured = passing_case(synthetic_case_name(270, 10, 1, true), 10, 12);
  secured.set_secured(true);
  *r.add_cases() = secured;
  const std::string md = loadtest_markdown(r);
  const auto section = md.find("## What DDS Security costs");
  ASSERT_NE(section, std::string::npos) << md;
  EXPECT_NE(
      md.find("| synthetic 270 agents @ 10 Hz | rc/trajectory_forecast | 4.00 / 8.00 | 6.00 / 12.00 | 1.50x / 1.50x | 80 / 80 | 80 / 80 |",
              section),
      std::string::npos)
      << md.substr(section);
  const std::string row = "| synthetic, 270 agents | 10 Hz | 1 |";
  ASSERT_NE(md.find(row), std::string::npos) << md;
  EXPECT_EQ(md.find(row), md.rfind(row)) << "one row in the sharding table: the unsecured case's";
  report::LoadTestReport plain_only;
  *plain_only.add_cases() = r.cases(0);
  EXPECT_EQ(latency_plot(r, 10), latency_plot(plain_only, 10)) << "the secured case is not plotted as a second point at 270 agents";
}

}  // namespace
}  // namespace roadcast::loadtest
