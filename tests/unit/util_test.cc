#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "util/progress_bar.h"

namespace roadcast::util {
namespace {

TEST(ProgressBar, PlainLinesOffATerminalAndReadableDurations) {
  EXPECT_EQ(ProgressBar::format_duration(3725), "1h02m");
  EXPECT_EQ(ProgressBar::format_duration(245), "4m05s");
  EXPECT_EQ(ProgressBar::format_duration(12.4), "12s");
  EXPECT_EQ(ProgressBar::format_duration(std::numeric_limits<double>::quiet_NaN()), "?");
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar("work", f);
    bar.update(1, 4, "loss 2", 30);
    bar.update(2, 4, "loss 1", 20);  // within the line period: not printed
    bar.update(4, 4, "done", 0);     // the end always is
    bar.finish();
  }
  std::rewind(f);
  char buf[256] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  EXPECT_EQ(std::string(buf, n), "work  25% loss 2, eta 30s\nwork 100% done, eta 0s\n");
}

}  // namespace
}  // namespace roadcast::util
