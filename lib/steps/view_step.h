// roadcast-view's processing of its four input topics, free of sockets: each sample checked and
// converted (a source id longer than the services take refused before anything of it is kept:
// it would be copied into every frame pending and every entity of every SceneUpdate; rc/agents
// as the services check frames; a graph edge outside its rows, a malformed trajectory forecast
// refused with the reason logged, one line per kind a second), the frame's parts assembled
// (view::SceneAssembly) and each frame shown as a SceneUpdate's JSON text. Not thread-safe: the
// caller serializes the calls.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/frame_validator.h"
#include "core/receiver_clock.h"
#include "roadcast_dds/roadcast.h"
#include "runtime/log_limiter.h"
#include "view/scene_assembly.h"
#include "view/scene_update.h"

namespace roadcast::steps {

class ViewStep {
 public:
  // scenes_wanted: whether anyone takes the scenes now; when not, frames are still assembled and
  // counted as shown (the next scene's deletions stay right) but their text is not made.
  // max_source_id_length: as the services' SourceLimits.
  ViewStep(
      const view::AssemblyLimits& limits, std::size_t max_source_id_length, core::ReceiverClock clock = core::steady_now_ns,
      std::function<bool()> scenes_wanted = [] { return true; });

  // Each returns the SceneUpdates of the frames it shows, oldest first.
  std::vector<std::string> process(const ::roadcast_msgs::msg::AgentFrame& sample);
  std::vector<std::string> process(const ::roadcast_msgs::msg::TrafficGraph& sample);
  std::vector<std::string> process(const ::roadcast_msgs::msg::TrajectoryForecast& sample);
  std::vector<std::string> process(const ::roadcast_msgs::msg::BehaviorForecast& sample);
  // The frames that waited long enough.
  std::vector<std::string> expire();

  struct Counts {
    std::uint64_t frames_shown = 0;
    std::uint64_t samples_refused = 0;
    std::uint64_t agents_refused = 0;
    view::SceneAssembly::Counts assembly;
  };
  Counts counts() const;

 private:
  std::vector<std::string> show(const std::vector<view::ViewFrame>& frames);
  // Whether the sample's source id is too long; if so, it is refused.
  bool oversized(const std::string& source_id, const char* what);
  void refuse(const std::string& source_id, const char* what, const std::string& why);

  std::size_t max_source_id_length_;
  std::function<bool()> scenes_wanted_;
  core::FrameValidator validator_;
  view::SceneAssembly assembly_;
  Counts counts_;
  runtime::LogLimiter log_;
};

}  // namespace roadcast::steps
