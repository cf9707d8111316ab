// roadcast-view's JSON writer: text nlohmann::json reads back to the same values (doubles to the
// bit), strings escaped, bytes that are not UTF-8 replaced, non-finite numbers as null.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "view/json_writer.h"

namespace roadcast::view {
namespace {

TEST(JsonWriter, NestedValuesReadBackExactly) {
  const double values[] = {0.0, -0.0, 0.1, 1.0 / 3.0, -6.3764256543034605, 1e308, 5e-324, 433.11624660244075};
  JsonWriter w;
  w.begin_object().key("numbers").begin_array();
  for (const double v : values) w.value(v);
  w.end_array().key("n").value(std::int64_t{-9'000'000'000'000'000'000}).key("ok").value(true).key("empty").empty_array();
  w.key("inner").begin_object().key("a").value(1).end_object().end_object();
  const auto j = nlohmann::json::parse(w.text());
  for (std::size_t i = 0; i < std::size(values); ++i) EXPECT_EQ(j["numbers"][i].get<double>(), values[i]) << i;
  EXPECT_EQ(j["n"].get<std::int64_t>(), -9'000'000'000'000'000'000);
  EXPECT_EQ(j["ok"], true);
  EXPECT_TRUE(j["empty"].empty());
  EXPECT_EQ(j["inner"]["a"], 1);
}

TEST(JsonWriter, StringsAreEscapedAndMadeUtf8AndNonFiniteNumbersAreNull) {
  JsonWriter w;
  w.begin_array()
      .value("quote \" backslash \\ newline \n tab \t nul")
      .value(std::string_view("\x00", 1))
      .value("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\x97")  // é € 🚗 stay
      .value("bad \xff \xc3 \xed\xa0\x80 \xc0\xaf end")    // stray, truncated, a surrogate, overlong
      .value(std::numeric_limits<double>::quiet_NaN())
      .value(-std::numeric_limits<double>::infinity())
      .end_array();
  const auto j = nlohmann::json::parse(w.text());
  EXPECT_EQ(j[0], "quote \" backslash \\ newline \n tab \t nul");
  EXPECT_EQ(j[1].get<std::string>(), std::string("\x00", 1));
  EXPECT_EQ(j[2], "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\x97");
  const std::string r = "\xef\xbf\xbd";
  EXPECT_EQ(j[3], "bad " + r + " " + r + " " + r + r + r + " " + r + r + " end");
  EXPECT_TRUE(j[4].is_null());
  EXPECT_TRUE(j[5].is_null());
}

TEST(JsonWriter, MillimetresAreWrittenShortAndRoundedHalfAwayFromZero) {
  JsonWriter w;
  w.begin_array();
  for (const double v : {12.5, 3.0, -0.0004, -1.2345, 0.001, -264.445573349862, 1e20}) w.value_mm(v);
  w.value_mm(std::numeric_limits<double>::infinity()).end_array();
  EXPECT_EQ(w.text(), "[12.5,3,0,-1.235,0.001,-264.446,1e+20,null]");
}

}  // namespace
}  // namespace roadcast::view
