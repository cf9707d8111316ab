#include "steps/spectrum_conversion.h"

#include <cmath>

namespace roadcast::steps {
namespace {
constexpr std::size_t kMaxForecastSteps = 100'000;
constexpr std::size_t kMaxSpectrumK = 64;  // GraphConfig.spectrum.k's bound
// Embedding rows are entries of unit eigenvectors; a little above 1 is rounding.
constexpr double kMaxEmbeddingEntry = 1.0 + 1e-9;
}  // namespace

core::Expected<forecast::SpectrumObservation> to_spectrum_observation(const ::roadcast_msgs::msg::TrafficGraph& m,
                                                                      config::BehaviorConfig::ThetaVariant variant) {
  const std::size_t n = m.agent_ids().size(), k = m.k();
  const auto& rates = variant == config::BehaviorConfig::WEIGHTED_DEGREE ? m.theta_rate_weighted() : m.theta_rate_distinct();
  if (k == 0 || m.embedding().size() != n * k || rates.size() != n) {
    return core::Unexpected{"graph of " + std::to_string(n) + " agents, k " + std::to_string(k) + " with an embedding of " +
                            std::to_string(m.embedding().size()) + " and " + std::to_string(rates.size()) + " theta' values"};
  }
  if (k > kMaxSpectrumK) {
    return core::Unexpected{"k " + std::to_string(k) + ", limit " + std::to_string(kMaxSpectrumK)};
  }
  // Found by fuzz_traffic_graph: a huge or non-finite entry went through stream 2 into a forecast
  // that was not finite.
  for (std::size_t i = 0; i < m.embedding().size(); ++i) {
    if (!(std::abs(m.embedding()[i]) <= kMaxEmbeddingEntry)) {
      return core::Unexpected{"embedding entry " + std::to_string(m.embedding()[i]) + " (agent row " + std::to_string(i / k) +
                              ") is not an entry of a unit eigenvector"};
    }
  }
  for (double r : rates) {
    if (std::isinf(r)) {  // NaN is theta' not yet defined
      return core::Unexpected{"an infinite theta'"};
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

core::Expected<std::vector<std::vector<double>>> forecast_theta_rates(const ::roadcast_msgs::msg::SpectrumForecast& m) {
  const std::size_t n = m.agent_ids().size(), steps = m.steps();
  // More steps than any config allows (horizon_steps <= 1000): refused before anything is sized by it.
  if (steps > kMaxForecastSteps) {
    return core::Unexpected{std::to_string(steps) + " forecast steps, limit " + std::to_string(kMaxForecastSteps)};
  }
  if (m.theta_rate().size() != n * steps) {
    return core::Unexpected{std::to_string(m.theta_rate().size()) + " theta' values for " + std::to_string(steps) + " steps of " +
                            std::to_string(n) + " agents"};
  }
  std::vector<std::vector<double>> out(steps);
  for (std::size_t s = 0; s < steps; ++s) out[s].assign(m.theta_rate().begin() + s * n, m.theta_rate().begin() + (s + 1) * n);
  return out;
}

}  // namespace roadcast::steps
