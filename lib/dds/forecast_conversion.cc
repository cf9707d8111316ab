#include "dds/forecast_conversion.h"

#include <algorithm>
#include <cmath>

namespace roadcast::dds {

namespace wire = ::roadcast_msgs::msg::AgentBehavior_Constants;
static_assert(static_cast<std::uint8_t>(behavior::BehaviorLabel::kOverspeeding) == wire::OVERSPEEDING &&
                  static_cast<std::uint8_t>(behavior::BehaviorLabel::kNeutral) == wire::NEUTRAL &&
                  static_cast<std::uint8_t>(behavior::BehaviorLabel::kUnderspeeding) == wire::UNDERSPEEDING &&
                  static_cast<std::uint8_t>(behavior::BehaviorLabel::kUnknown) == wire::UNKNOWN,
              "the behavior labels are the IDL's AgentBehavior_Constants");
namespace {
constexpr std::size_t kMaxForecastSteps = 100'000;
constexpr std::size_t kMaxSpectrumK = 64;  // GraphConfig.spectrum.k's bound
// Embedding rows are entries of unit eigenvectors; a little above 1 is rounding.
constexpr double kMaxEmbeddingEntry = 1.0 + 1e-9;

template <typename T>
T* resized(std::vector<T>& v, std::size_t n) {
  v.resize(n);
  return v.data();
}
}  // namespace

std::optional<forecast::SpectrumObservation> to_spectrum_observation(const ::roadcast_msgs::msg::TrafficGraph& m,
                                                                     config::BehaviorConfig::ThetaVariant variant, std::string& error) {
  const std::size_t n = m.agent_ids().size(), k = m.k();
  const auto& rates = variant == config::BehaviorConfig::WEIGHTED_DEGREE ? m.theta_rate_weighted() : m.theta_rate_distinct();
  if (k == 0 || m.embedding().size() != n * k || rates.size() != n) {
    error = "graph of " + std::to_string(n) + " agents, k " + std::to_string(k) + " with an embedding of " +
            std::to_string(m.embedding().size()) + " and " + std::to_string(rates.size()) + " theta' values";
    return std::nullopt;
  }
  if (k > kMaxSpectrumK) {
    error = "k " + std::to_string(k) + ", limit " + std::to_string(kMaxSpectrumK);
    return std::nullopt;
  }
  // Found by fuzz_traffic_graph: a huge or non-finite entry went through stream 2 into a forecast
  // that was not finite.
  for (std::size_t i = 0; i < m.embedding().size(); ++i) {
    if (!(std::abs(m.embedding()[i]) <= kMaxEmbeddingEntry)) {
      error = "embedding entry " + std::to_string(m.embedding()[i]) + " (agent row " + std::to_string(i / k) +
              ") is not an entry of a unit eigenvector";
      return std::nullopt;
    }
  }
  for (double r : rates) {
    if (std::isinf(r)) {  // NaN is theta' not yet defined
      error = "an infinite theta'";
      return std::nullopt;
    }
  }
  forecast::SpectrumObservation o;
  o.stamp_ns = m.stamp_ns();
  o.sequence = m.sequence_number();
  o.ids = m.agent_ids();
  o.embedding.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < k; ++j) o.embedding(i, j) = m.embedding()[i * k + j];
  }
  o.theta_rate = rates;
  return o;
}

::roadcast_msgs::msg::SpectrumForecast to_spectrum_forecast_message(const std::string& source_id, const std::string& method,
                                                                    const forecast::SpectrumForecast& f) {
  ::roadcast_msgs::msg::SpectrumForecast m;
  m.source_id(source_id);
  m.stamp_ns(f.stamp_ns);
  m.sequence_number(f.sequence);
  m.method(method);
  m.step_ns(f.step_ns);
  m.steps(static_cast<std::uint32_t>(f.embedding.size()));
  const std::size_t n = f.ids.size();
  const std::size_t k = f.embedding.empty() ? 0 : static_cast<std::size_t>(f.embedding.front().cols());
  m.k(static_cast<std::uint32_t>(k));
  m.agent_ids(f.ids);
  m.agent_method(f.methods);
  m.embedding().reserve(f.embedding.size() * n * k);
  for (const Eigen::MatrixXd& e : f.embedding) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < k; ++j) m.embedding().push_back(e(i, j));
    }
  }
  for (const auto& step : f.theta_rate) m.theta_rate().insert(m.theta_rate().end(), step.begin(), step.end());
  return m;
}

std::optional<std::vector<std::vector<double>>> forecast_theta_rates(const ::roadcast_msgs::msg::SpectrumForecast& m, std::string& error) {
  const std::size_t n = m.agent_ids().size(), steps = m.steps();
  // More steps than any config allows (horizon_steps <= 1000): refused before anything is sized by it.
  if (steps > kMaxForecastSteps) {
    error = std::to_string(steps) + " forecast steps, limit " + std::to_string(kMaxForecastSteps);
    return std::nullopt;
  }
  if (m.theta_rate().size() != n * steps) {
    error = std::to_string(m.theta_rate().size()) + " theta' values for " + std::to_string(steps) + " steps of " + std::to_string(n) +
            " agents";
    return std::nullopt;
  }
  std::vector<std::vector<double>> out(steps);
  for (std::size_t s = 0; s < steps; ++s) out[s].assign(m.theta_rate().begin() + s * n, m.theta_rate().begin() + (s + 1) * n);
  return out;
}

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
    }
  }
}

std::optional<forecast::ForecastPart> to_forecast_part(const ::roadcast_msgs::msg::TrajectoryForecast& m, std::string& error) {
  if (m.shard_count() == 0 || m.shard_index() >= m.shard_count()) {
    error = "shard_index " + std::to_string(m.shard_index()) + " of shard_count " + std::to_string(m.shard_count());
    return std::nullopt;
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
        error = "agent " + std::to_string(a.agent_id()) + ", mode " + std::to_string(k_mode) + ": its five sequences differ in length";
        return std::nullopt;
      }
      forecast::TrajectoryMode& mode = f.modes[k_mode];
      mode.probability = from.probability();
      mode.steps = forecast::GaussianSteps(n);
      std::copy_n(from.mean_x_m().data(), n, mode.steps.column(forecast::GaussianSteps::kMeanX));
      std::copy_n(from.mean_y_m().data(), n, mode.steps.column(forecast::GaussianSteps::kMeanY));
      std::copy_n(from.sigma_x_m().data(), n, mode.steps.column(forecast::GaussianSteps::kSigmaX));
      std::copy_n(from.sigma_y_m().data(), n, mode.steps.column(forecast::GaussianSteps::kSigmaY));
      std::copy_n(from.rho().data(), n, mode.steps.column(forecast::GaussianSteps::kRho));
    }
  }
  return part;
}

::roadcast_msgs::msg::BehaviorForecast to_behavior_message(const ::roadcast_msgs::msg::SpectrumForecast& from, const std::string& method,
                                                           const std::vector<behavior::AgentLabel>& labels) {
  return to_behavior_message(from.source_id(), from.stamp_ns(), from.sequence_number(), method,
                             static_cast<double>(from.steps()) * static_cast<double>(from.step_ns()) * 1e-9, labels);
}

::roadcast_msgs::msg::BehaviorForecast to_behavior_message(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence,
                                                           const std::string& method, double horizon_s,
                                                           const std::vector<behavior::AgentLabel>& labels) {
  ::roadcast_msgs::msg::BehaviorForecast m;
  m.source_id(source_id);
  m.stamp_ns(stamp_ns);
  m.sequence_number(sequence);
  m.method(method);
  m.horizon_s(horizon_s);
  for (const behavior::AgentLabel& l : labels) {
    ::roadcast_msgs::msg::AgentBehavior b;
    b.agent_id(l.agent_id);
    b.label(static_cast<std::uint8_t>(l.label));
    b.theta_rate(l.theta_rate);
    m.agents().push_back(b);
  }
  return m;
}

}  // namespace roadcast::dds
