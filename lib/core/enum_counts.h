// Counts by the values of a small enum (refusal reasons, service events).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace roadcast::core {

template <typename Enum, int kCount>
class EnumCounts {
 public:
  void add(Enum e, std::int64_t n = 1) { counts_[static_cast<std::size_t>(e)] += n; }
  std::int64_t count(Enum e) const { return counts_[static_cast<std::size_t>(e)]; }
  std::int64_t total() const {
    std::int64_t sum = 0;
    for (const auto c : counts_) sum += c;
    return sum;
  }
  EnumCounts& operator+=(const EnumCounts& other) {
    for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += other.counts_[i];
    return *this;
  }

 private:
  std::array<std::int64_t, kCount> counts_{};
};

}  // namespace roadcast::core
