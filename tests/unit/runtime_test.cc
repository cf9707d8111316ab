#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "graph_config.pb.h"
#include "runtime/installed_paths.h"
#include "runtime/log_limiter.h"
#include "runtime/text_proto.h"

namespace roadcast::runtime {
namespace {

// One line per reason per second on the receiver's clock, whatever the rate: a flood of one reason
// neither floods the log nor hides another reason, and the next line says how many were left out.
TEST(LogLimiter, OneLinePerReasonPerPeriodAndTheNextSaysHowManyWereLeftOut) {
  std::int64_t now_ns = 5'000'000'000;
  LogLimiter log(
      1'000'000'000, [&] { return now_ns; }, 3);
  ASSERT_EQ(log.admit("oversized_source_id"), 0u);
  for (int i = 0; i < 100'000; ++i) EXPECT_FALSE(log.admit("oversized_source_id"));
  EXPECT_EQ(log.admit("malformed_sample"), 0u) << "another reason has its own line";
  now_ns += 999'999'999;
  EXPECT_FALSE(log.admit("oversized_source_id"));
  now_ns += 1;
  EXPECT_EQ(log.admit("oversized_source_id"), 100'001u);
  EXPECT_FALSE(log.admit("oversized_source_id"));
  EXPECT_EQ(LogLimiter::left_out(0), "");
  EXPECT_EQ(LogLimiter::left_out(12), ", 12 more like it left out");
  // Past max_reasons the further reasons share one slot: a flood of made-up reasons is one line.
  EXPECT_EQ(log.admit("third"), 0u);
  EXPECT_EQ(log.admit("made-up-1"), 0u);
  for (int i = 2; i < 1000; ++i) EXPECT_FALSE(log.admit("made-up-" + std::to_string(i)));
}

// The data folder is found beside the program, as installed: this test runs in build/tests, and
// the build stages share/roadcast beside it, so the shipped profile and models are where the
// services look; $ROADCAST_DATA_DIR, when set, wins.
TEST(InstalledPaths, TheDataFolderIsBesideTheProgramUnlessTheEnvironmentNamesOne) {
  ::unsetenv("ROADCAST_DATA_DIR");
  EXPECT_EQ(program_dir(), std::filesystem::canonical("/proc/self/exe").parent_path());
  EXPECT_EQ(data_dir(), (program_dir() / ".." / "share" / "roadcast").lexically_normal());
  EXPECT_TRUE(std::filesystem::exists(data_file("dds/roadcast-loopback.xml"))) << data_file("dds/roadcast-loopback.xml");
  EXPECT_TRUE(std::filesystem::exists(data_file("models/stream1-synthetic.rcmodel")));
  ::setenv("ROADCAST_DATA_DIR", "/opt/elsewhere/data", 1);
  EXPECT_EQ(data_file("models/x.rcmodel"), "/opt/elsewhere/data/models/x.rcmodel");
  ::setenv("ROADCAST_DATA_DIR", "", 1);
  EXPECT_EQ(data_dir(), (program_dir() / ".." / "share" / "roadcast").lexically_normal()) << "empty: not set";
  ::unsetenv("ROADCAST_DATA_DIR");
}

TEST(TextProto, LoadsDefaultsAndOverridesAndNamesTheBadLine) {
  const std::string path = testing::TempDir() + "/graph.txt";
  { std::ofstream(path) << "# a comment\nmu_m: 7.5\n"; }
  config::GraphConfig c;
  load_text_proto(path, c);
  EXPECT_DOUBLE_EQ(c.mu_m(), 7.5);
  config::SpectrumConfig defaults;
  EXPECT_EQ(defaults.k(), 4);
  { std::ofstream(path) << "mu_m: 7.5\nradius: 3\n"; }
  try {
    load_text_proto(path, c);
    FAIL() << "an unknown field must be an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_text_proto(path + ".missing", c), std::runtime_error);
}

}  // namespace
}  // namespace roadcast::runtime
