// The front door of every stage that keeps per-source state: a frame's source name is checked,
// its state found or made (up to a limit), the frame validated against that source's history,
// and the gap in its sequence numbers counted. A refused frame leaves every state as it was.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/frame_validator.h"
#include "core/validation_limits.h"
#include "validation_config.pb.h"

namespace roadcast::core {

template <typename State>
class SourceAdmission {
 public:
  struct Admitted {
    ValidationResult validation;
    State* state = nullptr;        // null when the frame as a whole was refused
    std::uint64_t missed_frames = 0;  // sequence numbers skipped since the source's last frame
  };

  SourceAdmission(config::ValidationConfig config, std::function<State()> make_state)
      : config_(std::move(config)), make_state_(std::move(make_state)) {}

  // Validates `frame` in place (bad agents removed).
  Admitted admit(const std::string& source_id, Frame& frame) {
    Admitted a;
    auto refuse = [&](RejectReason reason, std::string detail) {
      a.validation.frame_accepted = false;
      a.validation.rejections.push_back({reason, std::nullopt, std::move(detail)});
      return std::move(a);
    };
    if (source_id.size() > config_.max_source_id_length()) {
      return refuse(RejectReason::kOversizedSourceId, "source id of " + std::to_string(source_id.size()) +
                                                          " characters, limit " +
                                                          std::to_string(config_.max_source_id_length()));
    }
    auto it = sources_.find(source_id);
    std::unique_ptr<Entry> fresh;
    Entry* entry = nullptr;
    if (it != sources_.end()) {
      entry = it->second.get();
    } else {
      if (sources_.size() >= config_.max_sources()) {
        return refuse(RejectReason::kTooManySources, "already " + std::to_string(sources_.size()) +
                                                         " sources, limit " + std::to_string(config_.max_sources()));
      }
      fresh = std::make_unique<Entry>(Entry{FrameValidator(validation_limits(config_)), make_state_(), std::nullopt});
      entry = fresh.get();
    }
    a.validation = entry->validator.validate(frame);
    if (!a.validation.frame_accepted) return a;
    if (fresh) entry = sources_.emplace(source_id, std::move(fresh)).first->second.get();  // kept once accepted
    if (entry->last_sequence && frame.sequence > *entry->last_sequence + 1) {
      a.missed_frames = frame.sequence - *entry->last_sequence - 1;
    }
    entry->last_sequence = frame.sequence;
    a.state = &entry->state;
    return a;
  }

  std::size_t sources() const { return sources_.size(); }

 private:
  struct Entry {
    FrameValidator validator;
    State state;
    std::optional<std::uint64_t> last_sequence;
  };
  config::ValidationConfig config_;
  std::function<State()> make_state_;
  std::map<std::string, std::unique_ptr<Entry>> sources_;
};

}  // namespace roadcast::core
