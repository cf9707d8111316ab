// What every stage returns for a sample: what it refused and why, the frames of the sample's
// source that never arrived before it, and the stage's output when there is one (unset when the
// sample as a whole was refused, or, for a join, while its frame waits for other parts).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "core/validation_result.h"

namespace roadcast::core {

template <typename Output>
struct StageResult {
  ValidationResult validation;
  std::uint64_t missed_frames = 0;  // the gap in the source's sequence numbers since its last sample
  std::optional<Output> output;

  // The sample as a whole refused, for `reason`: whatever output it had is dropped.
  void refuse(RejectReason reason, std::string detail) {
    validation.refuse(reason, std::move(detail));
    output.reset();
  }
  // The reason the sample as a whole was refused, when it was.
  std::optional<RejectReason> refused() const {
    const Rejection* r = validation.frame_refusal();
    return r ? std::optional<RejectReason>(r->reason) : std::nullopt;
  }
};

}  // namespace roadcast::core
