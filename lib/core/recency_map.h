// Values by key, kept in the order they were last touched, oldest first: the container every
// bounded table of RoadCast evicts from (the sources of a stage, the frames waiting to be joined,
// the view's sources). Finding a key is O(log n); the oldest entry, making an entry the newest
// and letting go of any entry are O(1). Iterators stay valid until their own entry is erased.
// The caller decides what "touched" means (a sample accepted, a frame's agents in) and what
// the bound is; the map only keeps the order.
#pragma once

#include <cstddef>
#include <iterator>
#include <list>
#include <map>
#include <utility>

namespace roadcast::core {

template <typename Key, typename Value>
class RecencyMap {
 public:
  struct Entry {
    Key key;
    Value value;
  };
  using iterator = typename std::list<Entry>::iterator;
  using const_iterator = typename std::list<Entry>::const_iterator;

  // Oldest first.
  iterator begin() { return order_.begin(); }
  iterator end() { return order_.end(); }
  const_iterator begin() const { return order_.begin(); }
  const_iterator end() const { return order_.end(); }
  std::size_t size() const { return order_.size(); }
  bool empty() const { return order_.empty(); }

  iterator find(const Key& key) {
    const auto it = index_.find(key);
    return it == index_.end() ? order_.end() : it->second;
  }
  // A new entry, the newest; `key` must not be in the map yet.
  iterator emplace_newest(const Key& key, Value value) {
    order_.push_back(Entry{key, std::move(value)});
    const auto it = std::prev(order_.end());
    index_.emplace(key, it);
    return it;
  }
  // Makes `it` the newest entry.
  void touch(iterator it) { order_.splice(order_.end(), order_, it); }
  // Returns the entry after `it`.
  iterator erase(iterator it) {
    index_.erase(it->key);
    return order_.erase(it);
  }
  // The entry `it`, moved out of the map.
  Entry take(iterator it) {
    index_.erase(it->key);
    Entry e = std::move(*it);
    order_.erase(it);
    return e;
  }

 private:
  std::list<Entry> order_;
  std::map<Key, iterator> index_;
};

}  // namespace roadcast::core
