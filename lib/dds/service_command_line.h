// The command line every service shares: the common flags plus --config FILE (protobuf text of
// the service's config message), then logging, signal handling and the config itself.
#pragma once

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "dds/program_options.h"
#include "dds/shm_cleanup.h"
#include "runtime/config_check.h"
#include "runtime/resident_heap.h"
#include "runtime/stop_signal.h"
#include "runtime/text_proto.h"
#include "topic_naming.pb.h"

namespace roadcast::dds {

template <typename Config>
class ServiceCommandLine {
 public:
  ServiceCommandLine(CLI::App& app, std::string service, const std::string& config_help) : service_(std::move(service)) {
    add_common_options(app, common_, service_);
    app.add_option("--config", config_path_, config_help + " in protobuf text format; absent fields keep their defaults")
        ->check(CLI::ExistingFile);
  }
  // After parsing: logs as the service, keeps its heap resident (runtime/resident_heap.h), turns
  // SIGINT/SIGTERM into a stop request, loads the config and checks it whole (throws with file and
  // line on one that does not parse, runtime::ConfigError naming every field out of its bounds), and
  // removes the shared-memory files dead participants left: all before the service joins the domain.
  Config start() {
    setup_logging(service_, common_);
    spdlog::debug("{}", runtime::keep_heap_resident().describe());
    runtime::install_stop_signal_handlers();
    Config config;
    if (!config_path_.empty()) runtime::load_text_proto(config_path_, config);
    runtime::check_config(config, config_origin());
    const ShmCleanup shm = remove_dead_shm_files();
    if (shm.segments_removed + shm.ports_removed > 0) {
      spdlog::info("removed the shared-memory files of dead participants: {} segments, {} ports ({} in use)", shm.segments_removed,
                   shm.ports_removed, shm.in_use);
    }
    return config;
  }
  const CommonOptions& common() const { return common_; }
  // The topics' naming: --topic-naming, else $ROADCAST_TOPIC_NAMING, else the config's.
  core::TopicNaming naming(const Config& config) const {
    return common_.naming(config.topic_naming() == ::roadcast::config::ROS2 ? core::TopicNaming::kRos2 : core::TopicNaming::kNative);
  }
  // Where paths inside the config are taken from: the config file's folder, else the current one.
  std::string config_dir() const {
    const std::string dir = std::filesystem::path(config_path_).parent_path().string();
    return dir.empty() ? "." : dir;
  }
  const std::string& service() const { return service_; }
  // What config errors name: the config file, or "defaults".
  std::string config_origin() const { return config_path_.empty() ? "defaults" : config_path_; }

 private:
  std::string service_;
  CommonOptions common_;
  std::string config_path_;
};

}  // namespace roadcast::dds
