// The front door of every stage that keeps per-source state of agent frames: a frame's order is
// checked and its source's state found, made, reset or evicted (core::SourceTable), and its
// content validated (core::FrameValidator: bad agents removed, bad frames refused). A refused
// frame leaves every state as it was, and is not counted again as missed by the next frame's
// sequence gap. run() is SourceTable::run, the one admission, for frames: what the graph,
// trajectory and learned behavior stages do with each.
#pragma once

#include <functional>
#include <string>

#include "core/frame_validator.h"
#include "core/source_table.h"
#include "core/stage_result.h"
#include "core/validation_limits.h"
#include "source_limits.pb.h"
#include "validation_config.pb.h"

namespace roadcast::core {

template <typename State>
class SourceAdmission {
 public:
  // agents_of counts the agents a state holds, for SourceLimits.max_tracked_agents_total.
  SourceAdmission(const config::ValidationConfig& validation, const config::SourceLimits& sources, std::function<State()> make_state,
                  std::function<std::size_t(const State&)> agents_of, ServiceEventSink sink, ReceiverClock clock = steady_now_ns)
      : validator_(validation_limits(validation)),
        table_(sources, std::move(make_state), std::move(sink), std::move(clock)),
        agents_of_(std::move(agents_of)) {}

  // SourceTable::run for a frame, its content checked by the validator (bad agents removed).
  template <typename Output, typename Work>
  StageResult<Output> run(const std::string& source_id, Frame& frame, Work&& work) {
    return table_.template run<Output>(
        source_id, frame.stamp_ns, frame.sequence,
        [&](ValidationResult& validation) {
          validation = validator_.validate(frame);
          return validation.frame_accepted;
        },
        std::forward<Work>(work), agents_of_);
  }
  // The agents every source's state holds.
  std::size_t tracked_agents() const { return table_.agents(agents_of_); }

  SourceTable<State>& table() { return table_; }
  const SourceTable<State>& table() const { return table_; }

 private:
  FrameValidator validator_;
  SourceTable<State> table_;
  std::function<std::size_t(const State&)> agents_of_;
};

}  // namespace roadcast::core
