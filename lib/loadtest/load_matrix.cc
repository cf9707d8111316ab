#include "loadtest/load_matrix.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace roadcast::loadtest {
namespace {

template <typename T>
std::vector<T> or_default(const google::protobuf::RepeatedField<T>& given, std::vector<T> fallback) {
  return given.empty() ? fallback : std::vector<T>(given.begin(), given.end());
}

double scored_duration_s(const config::LoadTestConfig& config, double rate_hz) {
  const double for_frames_s = rate_hz > 0 ? static_cast<double>(config.min_scored_frames()) / rate_hz : 0.0;
  return std::max(config.case_duration_s(), for_frames_s);
}

}  // namespace

std::string rate_label(double rate_hz) { return rate_hz > 0 ? fmt::format("{:g} Hz", rate_hz) : "flat out"; }

namespace {
std::string workers_label(unsigned workers) { return fmt::format("{} trajectory worker{}", workers, workers == 1 ? "" : "s"); }
}  // namespace

std::string synthetic_case_name(unsigned agents, double rate_hz, unsigned trajectory_workers, bool secured) {
  return fmt::format("synthetic {} agents @ {}", agents, rate_label(rate_hz)) +
         (trajectory_workers == 1 ? "" : ", " + workers_label(trajectory_workers)) + (secured ? ", secured" : "");
}

std::string lyft_case_name(double rate_hz, unsigned trajectory_workers, bool secured) {
  return fmt::format("lyft @ {}, {}", rate_label(rate_hz), workers_label(trajectory_workers)) + (secured ? ", secured" : "");
}

namespace {

LoadCaseSpec synthetic_case(const config::LoadTestConfig& config, unsigned agents, double rate, unsigned workers, bool secured) {
  LoadCaseSpec c;
  c.trajectory_workers = workers < 1 ? 1 : workers;
  c.name = synthetic_case_name(agents, rate, c.trajectory_workers, secured);
  // A secured floor is a floor of its own: the bare hop pays the encryption too.
  c.scene_key = fmt::format("synthetic-{}{}", agents, secured ? "-secured" : "");
  c.agents = agents;
  c.rate_hz = rate;
  c.duration_s = scored_duration_s(config, rate);
  c.secured = secured;
  return c;
}

LoadCaseSpec lyft_case(const config::LoadTestConfig& config, const std::string& lyft_path, double rate, unsigned workers, bool secured) {
  LoadCaseSpec c;
  c.trajectory_workers = workers < 1 ? 1 : workers;
  c.name = lyft_case_name(rate, c.trajectory_workers, secured);
  c.scene_key = secured ? "lyft-secured" : "lyft";
  c.synthetic = false;
  c.path = lyft_path;
  c.rate_hz = rate;
  c.duration_s = scored_duration_s(config, rate);
  c.secured = secured;
  return c;
}

}  // namespace

std::vector<LoadCaseSpec> load_matrix(const config::LoadTestConfig& config, const std::string& lyft_path) {
  std::vector<LoadCaseSpec> cases;
  for (const unsigned agents : or_default<std::uint32_t>(config.agent_counts(), {50, 145, 270, 1000})) {
    for (const double rate : or_default<double>(config.rates_hz(), {10, 20, 0})) {
      const std::vector<std::uint32_t> one = {1};
      for (const unsigned workers : rate == kSceneRateHz ? or_default<std::uint32_t>(config.synthetic_trajectory_workers(), {1, 2}) : one) {
        cases.push_back(synthetic_case(config, agents, rate, workers, false));
      }
    }
  }
  for (const unsigned agents : config.secured_agent_counts()) cases.push_back(synthetic_case(config, agents, kSceneRateHz, 1, true));
  if (lyft_path.empty()) return cases;
  for (const unsigned workers : or_default<std::uint32_t>(config.lyft_trajectory_workers(), {1, 2})) {
    for (const double rate : or_default<double>(config.lyft_rates_hz(), {10, 20, 200, 0}))
      cases.push_back(lyft_case(config, lyft_path, rate, workers, false));
  }
  for (const double rate : config.secured_lyft_rates_hz()) cases.push_back(lyft_case(config, lyft_path, rate, 1, true));
  return cases;
}

void check_case_timeouts(const std::vector<LoadCaseSpec>& cases, const config::LoadTestConfig& config) {
  for (const LoadCaseSpec& c : cases) {
    const double needed_s = config.warmup_s() + c.duration_s + config.drain_s();
    if (needed_s > config.case_timeout_s()) {
      throw std::invalid_argument(fmt::format("case \"{}\" needs {:g} s (warm-up {:g}, scored {:g}, drain {:g}), over case_timeout_s {:g}",
                                              c.name, needed_s, config.warmup_s(), c.duration_s, config.drain_s(),
                                              config.case_timeout_s()));
    }
  }
}

}  // namespace roadcast::loadtest
