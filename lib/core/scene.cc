#include "core/scene.h"

#include <algorithm>

namespace roadcast::core {

const Frame* Scene::frame_at(std::int64_t index) const {
  const auto it = std::lower_bound(frames.begin(), frames.end(), index, [](const Frame& f, std::int64_t i) { return f.index < i; });
  return (it != frames.end() && it->index == index) ? &*it : nullptr;
}

}  // namespace roadcast::core
