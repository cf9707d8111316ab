// The floor of the load test: a bare Fast DDS publisher of LoadProbe samples (a child process,
// `roadcast-loadtest probe`), so a hop of each payload size is measured between two processes
// on the same profile and QoS as the pipeline's, with nothing computed on either side.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dds/program_options.h"

namespace roadcast::loadtest {

// The probe's payload for a sample of `serialized_bytes` in all (its header takes the rest).
std::size_t probe_payload_bytes(std::uint64_t serialized_bytes);

struct ProbeOptions {
  dds::CommonOptions common;
  std::vector<std::uint64_t> sizes_bytes;
  int count = 100;  // per size
  double rate_hz = 50;
  int wait_subscribers = 1;
};

// Publishes `count` probes of each size in turn at rate_hz; returns the exit code.
int publish_probes(const ProbeOptions& options);

}  // namespace roadcast::loadtest
