#include "loadtest/frame_timeline.h"

#include <map>

#include <fmt/format.h>

namespace roadcast::loadtest {

std::string frame_timeline_csv(const std::vector<const FrameArrivals*>& topics, std::uint64_t first, std::uint64_t last) {
  std::vector<std::map<std::uint64_t, std::pair<std::int64_t, std::int64_t>>> frames;
  std::string out = "sequence,stamp_ns";
  for (const FrameArrivals* t : topics) {
    frames.push_back(t->whole_frames(first, last));
    out += "," + t->topic() + "_ms";
  }
  out += "\n";
  for (std::uint64_t s = first; s <= last; ++s) {
    std::string line;
    std::int64_t stamp_ns = 0;
    bool any = false;
    for (const auto& f : frames) {
      const auto it = f.find(s);
      line += ",";
      if (it == f.end()) continue;
      if (!any) stamp_ns = it->second.first;
      any = true;
      line += fmt::format("{:.3f}", static_cast<double>(it->second.second - stamp_ns) * 1e-6);
    }
    if (any) out += fmt::format("{},{}{}\n", s, stamp_ns, line);
  }
  return out;
}

}  // namespace roadcast::loadtest
