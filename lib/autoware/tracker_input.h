// RoadCast's input from Autoware's tracker, free of DDS: each TrackedObjects message as the next
// rc/agents frame of one source (AutowareInputConfig.tracker.source_id). The message becomes a frame by
// autoware::to_tracked_frame (refused whole in another frame than map_frame) and its agents are
// checked as the services check them. A message without objects is a clear road and goes out as
// an empty frame; one whose every object was refused goes out as none. Frames are numbered on
// from the last one published: a refused message takes no number, so the stages count no gap for
// what was counted here already.
#pragma once

#include <cstdint>
#include <string>

#include "autoware/tracked_frame.h"
#include "autoware/tracked_objects.h"
#include "autoware_input_config.pb.h"
#include "core/frame_validator.h"
#include "core/stage_result.h"

namespace roadcast::autoware {

class TrackerInput {
 public:
  explicit TrackerInput(const config::AutowareInputConfig& config);

  // The output: the message's frame (bad agents dropped), and what the tracker said of each of
  // them that RoadCast hands back (TrackedFrame::identity, in the frame's agent order).
  core::StageResult<TrackedFrame> process(const TrackedObjects& objects);
  const std::string& source_id() const { return source_id_; }
  // The sequence number of the next frame published.
  std::uint64_t next_sequence() const { return next_sequence_; }

 private:
  std::string map_frame_;
  std::string source_id_;
  core::FrameValidator validator_;
  std::uint64_t next_sequence_ = 0;
};

}  // namespace roadcast::autoware
