// The load cases of a LoadTestConfig, in the order they run: synthetic scenes of each agent count
// at each rate (at 10 Hz with each number of trajectory workers), then the Lyft scene at each rate
// with each number of trajectory workers.
#pragma once

#include <string>
#include <vector>

#include "loadtest_config.pb.h"

namespace roadcast::loadtest {

inline constexpr double kSceneRateHz = 10.0;  // the synthetic generator's and Lyft's recorded rate

struct LoadCaseSpec {
  std::string name;       // "synthetic 270 agents @ 10 Hz", "lyft @ flat out, 2 trajectory workers"
  std::string scene_key;  // cases of one key share payload sizes, hence one floor measurement
  bool synthetic = true;
  unsigned agents = 0;  // synthetic only
  std::string path;     // a recording otherwise
  double rate_hz = 0;   // 0: flat out
  unsigned trajectory_workers = 1;
  double duration_s = 0;  // scored, after the warm-up: case_duration_s, stretched by min_scored_frames
  bool secured = false;   // every process under DDS Security
};

// lyft_path is used as given (the caller resolves it); empty leaves the Lyft cases out.
std::vector<LoadCaseSpec> load_matrix(const config::LoadTestConfig& config, const std::string& lyft_path);
// Throws std::invalid_argument naming the first case whose warm-up, scored time and drain
// together exceed case_timeout_s: it would be cut short every time.
void check_case_timeouts(const std::vector<LoadCaseSpec>& cases, const config::LoadTestConfig& config);
std::string rate_label(double rate_hz);  // "10 Hz", "flat out"
std::string synthetic_case_name(unsigned agents, double rate_hz, unsigned trajectory_workers = 1, bool secured = false);
std::string lyft_case_name(double rate_hz, unsigned trajectory_workers, bool secured = false);

}  // namespace roadcast::loadtest
