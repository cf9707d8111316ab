// What the stages that keep agent histories per source (the trajectory stage, the learned
// behavior stage) do with a frame: admit it (core::SourceAdmission: order, state, content), then
// run their work on its source's history guarded, so a throw refuses the frame (internal_error)
// and resets that source while the stage goes on.
#pragma once

#include <string>

#include "core/service_event.h"
#include "core/source_admission.h"
#include "forecast/agent_history.h"

namespace roadcast::forecast {

// Fills result.validation, .missed_frames and .accepted (admitted and the work done; when not,
// the caller drops what the work made).
template <typename Result, typename Work>
void admit_and_run(core::SourceAdmission<AgentHistory>& sources, const std::string& source_id, core::Frame& frame, Result& result,
                   Work&& work) {
  auto admitted = sources.admit(source_id, frame);
  result.validation = std::move(admitted.validation);
  result.missed_frames = admitted.missed_frames;
  result.accepted = false;
  if (admitted.state == nullptr) return;
  AgentHistory& history = *admitted.state;
  if (const auto error = sources.table().run_guarded(source_id, [&] { work(history); })) {
    result.validation.refuse(core::RejectReason::kInternalError, *error);
    return;
  }
  sources.table().enforce_agent_budget(source_id, [](const AgentHistory& h) { return h.agents(); });
  result.accepted = true;
}

// history.update(frame), the agents it forgot at its cap told to `events` as kAgentEvicted.
inline void update_history(AgentHistory& history, const core::Frame& frame, const core::ServiceEventSink& events,
                           const std::string& source_id) {
  if (const std::size_t evicted = history.update(frame); evicted > 0 && events) {
    events(core::ServiceEvent::kAgentEvicted, source_id, evicted);
  }
}

}  // namespace roadcast::forecast
