// A value, or why there is none: what a conversion or a check returns, in place of an optional
// beside an out-string. The part of C++23's std::expected<T, std::string> that RoadCast uses,
// spelled the same (has_value, *, ->, value, error; made from core::Unexpected), so that it
// becomes that type when the build moves to C++23.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace roadcast::core {

// Why there is no value: a message for a log line or a refusal's detail.
struct Unexpected {
  std::string error;
};

template <typename T>
class Expected {
 public:
  Expected(T value) : state_(std::in_place_index<0>, std::move(value)) {}
  Expected(Unexpected why) : state_(std::in_place_index<1>, std::move(why.error)) {}

  bool has_value() const { return state_.index() == 0; }
  explicit operator bool() const { return has_value(); }
  T& operator*() { return std::get<0>(state_); }
  const T& operator*() const { return std::get<0>(state_); }
  T* operator->() { return &std::get<0>(state_); }
  const T* operator->() const { return &std::get<0>(state_); }
  // The value, or the error thrown as std::runtime_error: for callers that cannot go on without it.
  T& value() {
    if (!has_value()) throw std::runtime_error(error());
    return **this;
  }
  const std::string& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, std::string> state_;
};

}  // namespace roadcast::core
