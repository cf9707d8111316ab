// JSON text written as it goes, for roadcast-view's SceneUpdates: a frame of 270 agents is about
// 200,000 numbers, which nlohmann::json's tree of objects took 90 ms to build and print; written
// straight (numbers by std::to_chars, in the shortest form that reads back the same, or in
// millimetres) a fraction of that. Strings are
// escaped, and bytes that are not UTF-8 written as U+FFFD (a hostile source's ids need not be
// UTF-8); a non-finite number, which JSON cannot carry, is written as null.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace roadcast::view {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);  // of the object's next member
  JsonWriter& value(double v);
  // v to the millimetre, the text without trailing zeros: a point drawn, for which the shortest
  // exact form would be twice the text.
  JsonWriter& value_mm(double v);
  JsonWriter& value(std::int64_t v);
  JsonWriter& value(int v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& empty_array() { return begin_array().end_array(); }

  const std::string& text() const { return out_; }
  std::string take() { return std::move(out_); }
  void reserve(std::size_t bytes) { out_.reserve(bytes); }

 private:
  void separate();
  void string(std::string_view s);

  std::string out_;
  bool need_comma_ = false;
};

}  // namespace roadcast::view
