// What every RoadCast program does at start and at a failure it cannot go on from: a --log-level
// flag, logging to stderr under the program's name, and an escaped exception turned into a
// logged message and exit code 1 (never a crash), or 78 (EX_CONFIG) for a config that cannot run.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace roadcast::runtime {

void add_log_level_option(CLI::App& app, std::string& level);
void setup_logging(const std::string& name, const std::string& level);
int exit_code_of(const std::function<int()>& body);

}  // namespace roadcast::runtime
