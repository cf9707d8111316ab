#include "core/frame_validator.h"

#include <cmath>
#include <unordered_map>

namespace roadcast::core {
namespace {
bool finite(double v) { return std::isfinite(v); }
}  // namespace

std::optional<RejectReason> FrameValidator::check_agent(const Agent& a, std::string& detail) const {
  if (!finite(a.x_m) || !finite(a.y_m) || !finite(a.heading_rad) || !finite(a.length_m) || !finite(a.width_m) ||
      (a.has_velocity && (!finite(a.vx_mps) || !finite(a.vy_mps)))) {
    detail = "non-finite value";
    return RejectReason::kNonFiniteValue;
  }
  if (std::abs(a.x_m) > limits_.max_abs_coordinate_m || std::abs(a.y_m) > limits_.max_abs_coordinate_m) {
    detail = "coordinate beyond " + std::to_string(limits_.max_abs_coordinate_m) + " m";
    return RejectReason::kAbsurdCoordinate;
  }
  if (a.length_m < 0 || a.width_m < 0 || a.length_m > limits_.max_size_m || a.width_m > limits_.max_size_m) {
    detail = "size outside [0, " + std::to_string(limits_.max_size_m) + "] m";
    return RejectReason::kAbsurdSize;
  }
  if (a.has_velocity && std::hypot(a.vx_mps, a.vy_mps) > limits_.max_speed_mps) {
    detail = "speed above " + std::to_string(limits_.max_speed_mps) + " m/s";
    return RejectReason::kAbsurdVelocity;
  }
  if (static_cast<int>(a.cls) >= kAgentClassCount) {
    detail = "class code " + std::to_string(static_cast<int>(a.cls));
    return RejectReason::kUnknownClass;
  }
  return std::nullopt;
}

ValidationResult FrameValidator::validate(Frame& frame) {
  ValidationResult result;
  auto refuse_frame = [&](RejectReason r, std::string detail) {
    result.frame_accepted = false;
    result.rejections.push_back({r, std::nullopt, std::move(detail)});
    counts_.add(r);
    return result;
  };
  if (frame.agents.size() > limits_.max_agents) {
    return refuse_frame(RejectReason::kTooManyAgents,
                        std::to_string(frame.agents.size()) + " agents, limit " + std::to_string(limits_.max_agents));
  }
  if (frame.agents.empty() && limits_.reject_empty_frames) {
    return refuse_frame(RejectReason::kEmptyFrame, "no agents");
  }

  std::unordered_map<AgentId, int> id_uses;
  for (const Agent& a : frame.agents) ++id_uses[a.id];
  std::vector<Agent> kept;
  kept.reserve(frame.agents.size());
  for (const Agent& a : frame.agents) {
    std::string detail;
    std::optional<RejectReason> reason;
    if (id_uses[a.id] > 1) {
      reason = RejectReason::kDuplicateId;
      detail = "id used " + std::to_string(id_uses[a.id]) + " times in the frame";
    } else {
      reason = check_agent(a, detail);
    }
    if (reason) {
      result.rejections.push_back({*reason, a.id, std::move(detail)});
      counts_.add(*reason);
    } else {
      kept.push_back(a);
    }
  }
  frame.agents = std::move(kept);
  return result;
}

}  // namespace roadcast::core
