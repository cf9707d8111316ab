#include "steps/trajectory_conversion.h"

#include <algorithm>
#include <cstdint>

namespace roadcast::steps {
namespace {
template <typename T>
T* resized(std::vector<T>& v, std::size_t n) {
  v.resize(n);
  return v.data();
}
}  // namespace

void to_trajectory_message(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence, const std::string& method,
                           std::int64_t step_ns, const core::AgentShard& shard, const std::vector<forecast::AgentForecast>& forecasts,
                           ::roadcast_msgs::msg::TrajectoryForecast& m) {
  m.source_id(source_id);
  m.stamp_ns(stamp_ns);
  m.sequence_number(sequence);
  m.method(method);
  m.step_ns(step_ns);
  m.shard_index(shard.index());
  m.shard_count(shard.count());
  // resize, not clear-and-push: every nested sequence keeps its capacity from the frames before.
  m.agents().resize(forecasts.size());
  for (std::size_t k = 0; k < forecasts.size(); ++k) {
    const forecast::AgentForecast& f = forecasts[k];
    ::roadcast_msgs::msg::AgentTrajectory& a = m.agents()[k];
    a.agent_id(f.id);
    a.method(f.method);
    a.modes().resize(f.modes.size());
    for (std::size_t k_mode = 0; k_mode < f.modes.size(); ++k_mode) {
      const forecast::TrajectoryMode& from = f.modes[k_mode];
      ::roadcast_msgs::msg::TrajectoryMode& mode = a.modes()[k_mode];
      mode.probability(from.probability);
      const forecast::GaussianSteps& g = from.steps;
      const std::size_t n = g.size();
      // The generated accessors are calls into the type support library: each sequence is
      // reached once and filled from its column in one pass (the spread narrowed to float).
      std::copy_n(g.column(forecast::GaussianSteps::kMeanX), n, resized(mode.mean_x_m(), n));
      std::copy_n(g.column(forecast::GaussianSteps::kMeanY), n, resized(mode.mean_y_m(), n));
      std::copy_n(g.column(forecast::GaussianSteps::kSigmaX), n, resized(mode.sigma_x_m(), n));
      std::copy_n(g.column(forecast::GaussianSteps::kSigmaY), n, resized(mode.sigma_y_m(), n));
      std::copy_n(g.column(forecast::GaussianSteps::kRho), n, resized(mode.rho(), n));
      mode.steps_past_lanes(static_cast<std::uint32_t>(from.steps_past_lanes));
    }
  }
}

core::Expected<forecast::ForecastPart> to_forecast_part(const ::roadcast_msgs::msg::TrajectoryForecast& m) {
  if (m.shard_count() == 0 || m.shard_index() >= m.shard_count()) {
    return core::Unexpected{"shard_index " + std::to_string(m.shard_index()) + " of shard_count " + std::to_string(m.shard_count())};
  }
  forecast::ForecastPart part;
  part.source_id = m.source_id();
  part.stamp_ns = m.stamp_ns();
  part.sequence = m.sequence_number();
  part.step_ns = m.step_ns();
  part.shard_index = m.shard_index();
  part.shard_count = m.shard_count();
  part.agents.resize(m.agents().size());
  for (std::size_t k = 0; k < m.agents().size(); ++k) {
    const ::roadcast_msgs::msg::AgentTrajectory& a = m.agents()[k];
    forecast::AgentForecast& f = part.agents[k];
    f.id = a.agent_id();
    f.method = a.method();
    f.modes.resize(a.modes().size());
    for (std::size_t k_mode = 0; k_mode < a.modes().size(); ++k_mode) {
      const ::roadcast_msgs::msg::TrajectoryMode& from = a.modes()[k_mode];
      const std::size_t n = from.mean_x_m().size();
      if (from.mean_y_m().size() != n || from.sigma_x_m().size() != n || from.sigma_y_m().size() != n || from.rho().size() != n) {
        return core::Unexpected{"agent " + std::to_string(a.agent_id()) + ", mode " + std::to_string(k_mode) +
                                ": its five sequences differ in length"};
      }
      if (from.steps_past_lanes() > n) {
        return core::Unexpected{"agent " + std::to_string(a.agent_id()) + ", mode " + std::to_string(k_mode) + ": steps_past_lanes " +
                                std::to_string(from.steps_past_lanes()) + " of " + std::to_string(n) + " steps"};
      }
      forecast::TrajectoryMode& mode = f.modes[k_mode];
      mode.probability = from.probability();
      mode.steps = forecast::GaussianSteps(n);
      std::copy_n(from.mean_x_m().data(), n, mode.steps.column(forecast::GaussianSteps::kMeanX));
      std::copy_n(from.mean_y_m().data(), n, mode.steps.column(forecast::GaussianSteps::kMeanY));
      std::copy_n(from.sigma_x_m().data(), n, mode.steps.column(forecast::GaussianSteps::kSigmaX));
      std::copy_n(from.sigma_y_m().data(), n, mode.steps.column(forecast::GaussianSteps::kSigmaY));
      std::copy_n(from.rho().data(), n, mode.steps.column(forecast::GaussianSteps::kRho));
      mode.steps_past_lanes = from.steps_past_lanes();
    }
  }
  return part;
}

}  // namespace roadcast::steps
