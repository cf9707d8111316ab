// The front door of every stage that keeps per-source state of agent frames: a frame's order is
// checked and its source's state found, made, reset or evicted (core::SourceTable), and its
// content validated (core::FrameValidator: bad agents removed, bad frames refused). A refused
// frame leaves every state as it was, and is not counted again as missed by the next frame's
// sequence gap.
#pragma once

#include <functional>
#include <string>

#include "core/frame_validator.h"
#include "core/source_table.h"
#include "core/validation_limits.h"
#include "source_limits.pb.h"
#include "validation_config.pb.h"

namespace roadcast::core {

template <typename State>
class SourceAdmission {
 public:
  struct Admitted {
    ValidationResult validation;
    State* state = nullptr;           // null when the frame as a whole was refused
    std::uint64_t missed_frames = 0;  // sequence numbers never seen since the source's last frame
  };

  SourceAdmission(const config::ValidationConfig& validation, const config::SourceLimits& sources, std::function<State()> make_state,
                  ServiceEventSink sink, ReceiverClock clock = steady_now_ns)
      : validator_(validation_limits(validation)), table_(sources, std::move(make_state), std::move(sink), std::move(clock)) {}

  // Validates `frame` in place (bad agents removed) once its order is found good.
  Admitted admit(const std::string& source_id, Frame& frame) {
    Admitted a;
    auto t = table_.admit(source_id, frame.stamp_ns, frame.sequence, [&] {
      a.validation = validator_.validate(frame);
      return a.validation.frame_accepted;
    });
    if (t.refused) {
      a.validation.frame_accepted = false;
      a.validation.rejections.push_back({*t.refused, std::nullopt, std::move(t.detail)});
    }
    a.state = t.state;
    a.missed_frames = t.missed_frames;
    return a;
  }

  SourceTable<State>& table() { return table_; }
  const SourceTable<State>& table() const { return table_; }

 private:
  FrameValidator validator_;
  SourceTable<State> table_;
};

}  // namespace roadcast::core
