#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "graph_config.pb.h"
#include "runtime/installed_paths.h"
#include "runtime/text_proto.h"

namespace roadcast::runtime {
namespace {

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
