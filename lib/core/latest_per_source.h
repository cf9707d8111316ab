// What a service holds between a sample's arrival and its processing: the newest few samples of
// each source (depth), no more. A source that bursts beyond its depth lets go of its own oldest
// pending sample (which never reaches the stage: the gap in its sequence numbers counts it as
// dropped) and cannot push out the samples of others; sources are served round robin, one sample
// each in turn, so none waits behind another's burst. Thread-safe: DDS's receive thread offers,
// the service's loop takes. Bounded: depth samples for each of at most max_sources sources;
// beyond, the source that has waited longest is let go.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

namespace roadcast::core {

template <typename T>
class LatestPerSource {
 public:
  LatestPerSource(std::size_t max_sources, std::size_t depth) : max_sources_(max_sources), depth_(depth) {}

  // Returns how many pending samples it let go of: an older one of the same source, or all of the
  // source that had waited longest when this one is one more than max_sources.
  std::size_t offer(const std::string& source_id, T sample) {
    std::size_t let_go = 0;
    {
      std::lock_guard lock(mutex_);
      auto [it, inserted] = pending_.try_emplace(source_id);
      it->second.push_back(std::move(sample));
      if (it->second.size() > depth_) {
        it->second.pop_front();
        let_go = 1;
      }
      if (inserted) {
        turn_.push_back(source_id);
        if (turn_.size() > max_sources_) {
          const auto oldest = pending_.find(turn_.front());
          let_go += oldest->second.size();
          pending_.erase(oldest);
          turn_.pop_front();
        }
      }
    }
    ready_.notify_one();
    return let_go;
  }

  // The oldest pending sample of the source whose turn it is, waiting up to `timeout` for one.
  std::optional<T> take(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!ready_.wait_for(lock, timeout, [&] { return !turn_.empty(); })) return std::nullopt;
    const std::string source = std::move(turn_.front());
    turn_.pop_front();
    auto it = pending_.find(source);
    T sample = std::move(it->second.front());
    it->second.pop_front();
    if (it->second.empty()) {
      pending_.erase(it);
    } else {
      turn_.push_back(source);  // its next sample waits for the others' turns
    }
    return sample;
  }

  std::size_t sources() const {
    std::lock_guard lock(mutex_);
    return turn_.size();
  }

 private:
  std::size_t max_sources_;
  std::size_t depth_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::unordered_map<std::string, std::deque<T>> pending_;
  std::deque<std::string> turn_;  // sources with pending samples, in turn order
};

}  // namespace roadcast::core
