// A consumer that subscribes and never reads (`roadcast-loadtest stall TOPIC`): what a hung or
// overwhelmed subscriber looks like to RoadCast's writers. With --keep-all N its reader keeps
// every sample up to N and then refuses more (never acknowledging them), the worst a reliable
// reader can do; by default it keeps the last 32 like any reader on the data QoS.
#pragma once

#include <string>

#include "dds/program_options.h"

namespace roadcast::loadtest {

struct StallOptions {
  dds::CommonOptions common;
  std::string topic;
  int keep_all = 0;  // 0: keep last 32
};

// Subscribes and waits for SIGINT or SIGTERM; returns the exit code.
int stall(const StallOptions& options);

}  // namespace roadcast::loadtest
