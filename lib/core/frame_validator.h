// Checks a frame's content before any stage uses it: a bad agent is dropped, a bad frame is
// refused, each with a counted reason and a message; valid data around them is kept. The order of
// a source's frames is core::SourceTable's to check.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/rejection.h"
#include "core/validation_result.h"

namespace roadcast::core {

struct ValidationLimits {
  // Larger than any map frame in use (ECEF is ~6.4e6 m); beyond it a coordinate is garbage.
  double max_abs_coordinate_m = 1e7;
  double max_size_m = 50.0;  // length or width
  double max_speed_mps = 100.0;
  std::size_t max_agents = 5000;
  bool reject_empty_frames = false;  // an empty road is valid in a recording; a service may refuse it
};

class FrameValidator {
 public:
  explicit FrameValidator(ValidationLimits limits = {}) : limits_(limits) {}

  // Removes bad agents from `frame` in place; returns what was refused and why. When the frame as a
  // whole is refused it is left untouched.
  ValidationResult validate(Frame& frame);
  const RejectionCounts& counts() const { return counts_; }

 private:
  std::optional<RejectReason> check_agent(const Agent& a, std::string& detail) const;

  ValidationLimits limits_;
  RejectionCounts counts_;
};

}  // namespace roadcast::core
