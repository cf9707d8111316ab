// A recording of one source: frames at a fixed step, in time order, with gaps left as gaps.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/frame.h"

namespace roadcast::core {

struct Scene {
  std::string name;  // the file or generator it came from
  // The recording it is of, the key splits are made on: its file's name, or the location and
  // number of a recording whose agents come in several files (INTERACTION's vehicle and pedestrian
  // files of one recording), so that they fall on one side and equal names of other places do not.
  std::string recording;
  // Where it was recorded, when the dataset names the place (INTERACTION's location folder, whose
  // map is maps/<place>.osm); empty when it does not. Evaluations report each place apart.
  std::string place;
  std::int64_t step_ns = 0;
  // Frames in increasing index (and stamp) order; an index missing here is a gap.
  std::vector<Frame> frames;
  // The source's own id for each agent (Argoverse's UUIDs, say), for reports.
  std::map<AgentId, std::string> source_ids;
  // Frames whose stamp lies more than a quarter step off the grid (irregularly sampled sources).
  std::int64_t off_grid_frames = 0;
  // Frames of the source dropped because their stamp fell on the grid slot of the frame before.
  std::int64_t skipped_frames = 0;

  double step_s() const { return static_cast<double>(step_ns) * 1e-9; }
  // Sampled off its step: stamps jitter by a few ms everywhere, so irregular means a tenth of the
  // frames off the grid, or any frame lost to a shared slot. Evaluations report such scenes apart.
  bool irregular() const { return skipped_frames > 0 || 10 * off_grid_frames > static_cast<std::int64_t>(frames.size()); }
  // The frame at a grid index, or nullptr for a gap or an index out of range.
  const Frame* frame_at(std::int64_t index) const;
};

}  // namespace roadcast::core
