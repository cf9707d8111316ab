// Stream 2's input and output, free of DDS: what rc/graph says of each agent's spectrum, and the
// forecast of it over the next steps.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/agent.h"

namespace roadcast::forecast {

// One frame's spectra as the graph stage published them.
struct SpectrumObservation {
  std::int64_t stamp_ns = 0;
  std::uint64_t sequence = 0;
  std::vector<core::AgentId> ids;  // rows
  Eigen::MatrixXd embedding;       // n x k: each agent's coordinates in its component's eigenvectors
  std::vector<double> theta_rate;  // n: theta' (1/s) of the configured reading; NaN while undefined
};

struct SpectrumForecast {
  std::int64_t stamp_ns = 0;  // of the observation it forecasts from
  std::uint64_t sequence = 0;
  std::int64_t step_ns = 0;
  std::vector<core::AgentId> ids;
  std::vector<std::string> methods;             // per agent: the model, or the baseline that stood in
  std::vector<Eigen::MatrixXd> embedding;       // per step, n x k
  std::vector<std::vector<double>> theta_rate;  // per step, n
};

}  // namespace roadcast::forecast
