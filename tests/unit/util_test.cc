#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "util/npy_file.h"
#include "util/printable.h"
#include "util/progress_bar.h"
#include "util/utf8.h"

namespace roadcast::util {
namespace {

TEST(NpyFile, WritesNumpysFormatWithItsPaddedHeaderAndRefusesAShortArray) {
  // numpy.lib.format: the preamble and the header a multiple of 64 bytes, the header's last byte a newline.
  for (const std::vector<std::size_t>& shape : {std::vector<std::size_t>{3}, {2, 3}, {4, 1, 2}}) {
    const std::string header = npy_header(shape);
    EXPECT_EQ((10 + header.size()) % 64, 0u);
    EXPECT_EQ(header.back(), '\n');
  }
  EXPECT_EQ(npy_header({3}).substr(0, 61), "{'descr': '<f4', 'fortran_order': False, 'shape': (3,), }    ");
  EXPECT_NE(npy_header({2, 3}).find("'shape': (2, 3), }"), std::string::npos);

  const std::string path = ::testing::TempDir() + "/npy_file_test.npy";
  write_npy_f32(path, {2, 2}, {1.0f, 2.0f, 3.0f, -0.5f});
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), 128u + 4 * sizeof(float));
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  EXPECT_EQ(static_cast<unsigned char>(bytes[8]) + 256 * static_cast<unsigned char>(bytes[9]), 118);
  float last = 0;
  std::memcpy(&last, bytes.data() + 128 + 3 * sizeof(float), sizeof(float));
  EXPECT_EQ(last, -0.5f);
  EXPECT_THROW(write_npy_f32(path, {2, 3}, {1.0f}), std::invalid_argument);
  EXPECT_THROW(write_npy_f32(::testing::TempDir() + "/no/such/folder/a.npy", {1}, {1.0f}), std::runtime_error);
}

TEST(Utf8, TellsWellFormedSequencesFromStrayBytes) {
  EXPECT_EQ(utf8_sequence_length("\xc3\xa9", 0), 2u);          // é
  EXPECT_EQ(utf8_sequence_length("\xe2\x82\xac", 0), 3u);      // €
  EXPECT_EQ(utf8_sequence_length("\xf0\x9f\x9a\x97", 0), 4u);  // a car
  EXPECT_EQ(utf8_sequence_length("a", 0), 0u);                 // ASCII is no sequence
  EXPECT_EQ(utf8_sequence_length("\xc0\xaf", 0), 0u);          // overlong
  EXPECT_EQ(utf8_sequence_length("\xed\xa0\x80", 0), 0u);      // a surrogate
  EXPECT_EQ(utf8_sequence_length("\xe2\x82", 0), 0u);          // cut short
  EXPECT_EQ(utf8_sequence_length("\x80", 0), 0u);              // a continuation byte alone
}

TEST(Printable, EscapesControlBytesAndCutsLongTextWithItsLength) {
  EXPECT_EQ(printable("replay-0"), "replay-0");
  EXPECT_EQ(printable("a\nb\tc\\d"), "a\\nb\\tc\\\\d");
  EXPECT_EQ(printable(std::string("a\0b\x1b[2J\x7f", 8)), "a\\x00b\\x1b[2J\\x7f");
  EXPECT_EQ(printable("caf\xc3\xa9 \xff"), "caf\xc3\xa9 \\xff");  // UTF-8 kept, a stray byte escaped
  const std::string long_id(1'000'000, 'x');
  EXPECT_EQ(printable(long_id, 8), "xxxxxxxx...(1000000 bytes)");
  EXPECT_EQ(printable("\xc3\xa9\xc3\xa9", 3), "\xc3\xa9...(4 bytes)") << "a sequence is never split";
  EXPECT_EQ(printable(long_id, std::string::npos).size(), long_id.size());
}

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
