// What was refused in a sample and why: bad agents dropped (the rest kept) or the sample as a
// whole refused, each with a counted reason and a message.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/rejection.h"

namespace roadcast::core {

struct Rejection {
  RejectReason reason;
  std::optional<AgentId> agent;  // unset for a rejection of the sample as a whole
  std::string detail;
};

struct ValidationResult {
  bool frame_accepted = true;
  std::vector<Rejection> rejections;
  // The sample as a whole refused, for `reason`.
  void refuse(RejectReason reason, std::string detail) {
    frame_accepted = false;
    rejections.push_back({reason, std::nullopt, std::move(detail)});
  }
  // Why the sample as a whole was refused; null when it was not.
  const Rejection* frame_refusal() const {
    if (frame_accepted) return nullptr;
    for (const Rejection& r : rejections) {
      if (!r.agent) return &r;
    }
    return nullptr;
  }
};

}  // namespace roadcast::core
