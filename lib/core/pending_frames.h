// Frames that arrive in parts, on several topics and in any order, waiting for the rest: the one
// join of roadcast-autoware (autoware::FrameJoin) and roadcast-view (view::SceneAssembly). A frame
// is found by its key (source_id, stamp_ns, sequence_number, or a source's own part of it) and
// kept in the order of arrival. State is bounded by count (a new frame past max_frames lets go of
// the oldest first) and by the receiver's clock (a frame is due once max_wait has passed since its
// first part), never by the stamps a source sends. What the parts are, when a frame is complete
// and what becomes of one let go of is the caller's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <optional>
#include <utility>
#include <vector>

#include "core/recency_map.h"

namespace roadcast::core {

template <typename Key, typename Parts>
class PendingFrames {
 public:
  struct Frame {
    std::int64_t first_arrival_ns = 0;  // the receiver's clock
    Parts parts;
  };
  using Frames = RecencyMap<Key, Frame>;
  using Entry = typename Frames::Entry;
  using iterator = typename Frames::iterator;

  PendingFrames(std::size_t max_frames, std::int64_t max_wait_ns) : max_frames_(max_frames), max_wait_ns_(max_wait_ns) {}

  // The frame of `key`, made at `now` when new. Making it past max_frames lets go of the oldest
  // frame first: moved into `let_go`, for the caller to hand out or count.
  iterator entry(const Key& key, std::int64_t now, std::optional<Entry>& let_go) {
    if (const auto it = frames_.find(key); it != frames_.end()) return it;
    if (frames_.size() >= max_frames_ && !frames_.empty()) let_go = take(frames_.begin());
    return frames_.emplace_newest(key, Frame{now, Parts{}});
  }
  // The frames due by `now`, oldest first, taken out.
  std::vector<Entry> take_due(std::int64_t now) {
    std::vector<Entry> due;
    for (auto it = frames_.begin(); it != frames_.end();) {
      const auto next = std::next(it);
      if (now - it->value.first_arrival_ns >= max_wait_ns_) due.push_back(frames_.take(it));
      it = next;
    }
    return due;
  }
  // The frame `it`, taken out.
  Entry take(iterator it) { return frames_.take(it); }
  // Moves `it` to the end of the arrival order, as if it arrived now (its wait still runs from
  // its first part).
  void touch(iterator it) { frames_.touch(it); }

  iterator find(const Key& key) { return frames_.find(key); }
  iterator begin() { return frames_.begin(); }
  iterator end() { return frames_.end(); }
  typename Frames::const_iterator begin() const { return frames_.begin(); }
  typename Frames::const_iterator end() const { return frames_.end(); }
  std::size_t size() const { return frames_.size(); }
  bool empty() const { return frames_.empty(); }

 private:
  std::size_t max_frames_;
  std::int64_t max_wait_ns_;
  Frames frames_;
};

}  // namespace roadcast::core
