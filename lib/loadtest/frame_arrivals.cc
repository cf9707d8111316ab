#include "loadtest/frame_arrivals.h"

#include <algorithm>
#include <vector>

#include "loadtest/latency_summary.h"
#include "util/percentile.h"

namespace roadcast::loadtest {

void FrameArrivals::record(std::uint64_t sequence, std::int64_t stamp_ns, std::int64_t received_ns, std::uint32_t parts,
                           std::uint64_t payload_bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  Frame& f = frames_[sequence];
  if (f.parts_received >= std::max<std::uint32_t>(parts, 1)) {
    ++duplicates_;
    return;
  }
  f.stamp_ns = stamp_ns;
  f.parts_expected = std::max<std::uint32_t>(parts, 1);
  ++f.parts_received;
  f.last_received_ns = std::max(f.last_received_ns, received_ns);
  f.payload_bytes += payload_bytes;
}

std::uint64_t FrameArrivals::duplicates() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return duplicates_;
}

std::optional<std::uint64_t> FrameArrivals::first_received_from(std::int64_t received_ns) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [sequence, f] : frames_) {
    if (f.last_received_ns >= received_ns) return sequence;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> FrameArrivals::last() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (frames_.empty()) return std::nullopt;
  return frames_.rbegin()->first;
}

std::optional<std::int64_t> FrameArrivals::received_of(std::uint64_t sequence) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = frames_.find(sequence);
  if (it == frames_.end()) return std::nullopt;
  return it->second.last_received_ns;
}

bool FrameArrivals::whole(std::uint64_t sequence) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = frames_.find(sequence);
  return it != frames_.end() && it->second.parts_received >= it->second.parts_expected;
}

std::map<std::uint64_t, std::pair<std::int64_t, std::int64_t>> FrameArrivals::whole_frames(std::uint64_t first, std::uint64_t last) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::uint64_t, std::pair<std::int64_t, std::int64_t>> out;
  for (auto it = frames_.lower_bound(first); it != frames_.end() && it->first <= last; ++it) {
    if (it->second.parts_received >= it->second.parts_expected) out[it->first] = {it->second.stamp_ns, it->second.last_received_ns};
  }
  return out;
}

report::TopicLoad FrameArrivals::score(std::uint64_t first, std::uint64_t last, double window_s, const FrameArrivals* origin) const {
  // The origin's arrival times first: its lock is not taken under this one.
  std::map<std::uint64_t, std::int64_t> origin_ns;
  if (origin != nullptr) {
    std::lock_guard<std::mutex> lock(origin->mutex_);
    for (auto it = origin->frames_.lower_bound(first); it != origin->frames_.end() && it->first <= last; ++it) {
      origin_ns[it->first] = it->second.last_received_ns;
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  report::TopicLoad t;
  t.set_topic(topic_);
  const std::uint64_t expected = last >= first ? last - first + 1 : 0;
  t.set_expected(expected);
  std::vector<double> latency_ms, bytes;
  std::uint64_t whole = 0;
  for (auto it = frames_.lower_bound(first); it != frames_.end() && it->first <= last; ++it) {
    const Frame& f = it->second;
    if (f.parts_received < f.parts_expected) continue;
    ++whole;
    bytes.push_back(static_cast<double>(f.payload_bytes));
    std::int64_t from_ns = f.stamp_ns;
    if (origin != nullptr) {
      const auto o = origin_ns.find(it->first);
      if (o == origin_ns.end()) continue;  // the load test itself missed that input frame
      from_ns = o->second;
    }
    latency_ms.push_back(static_cast<double>(f.last_received_ns - from_ns) * 1e-6);
  }
  t.set_received(whole);
  t.set_missing(expected - whole);
  t.set_throughput_hz(window_s > 0 ? static_cast<double>(whole) / window_s : 0.0);
  // Halves in arrival order of the source frames (latency_ms is in sequence order here).
  const std::size_t half = latency_ms.size() / 2;
  std::vector<double> first_half(latency_ms.begin(), latency_ms.begin() + static_cast<std::ptrdiff_t>(half));
  std::vector<double> second_half(latency_ms.begin() + static_cast<std::ptrdiff_t>(half), latency_ms.end());
  t.set_first_half_p50_ms(util::nearest_rank(first_half, 0.5));
  t.set_second_half_p50_ms(util::nearest_rank(second_half, 0.5));
  t.set_first_half_p99_ms(util::nearest_rank(first_half, 0.99));
  t.set_second_half_p99_ms(util::nearest_rank(second_half, 0.99));
  t.set_payload_bytes_p50(static_cast<std::uint64_t>(util::nearest_rank(bytes, 0.5)));
  *t.mutable_latency() = summarize_latency(std::move(latency_ms));
  return t;
}

}  // namespace roadcast::loadtest
