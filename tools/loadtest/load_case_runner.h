// Runs load cases: per case, starts the four services (one trajectory process per shard), replays
// the case's scene with roadcast-replay, records every output topic as a consumer would, reads
// CPU and memory of each process from /proc and each service's last rc/status, measures the bare
// floor for the case's payload sizes, and stops everything it started. Or, with use_running,
// drives services that are already up and reads what they report.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "dds/participant.h"
#include "dds/program_options.h"
#include "loadtest/frame_arrivals.h"
#include "loadtest/load_matrix.h"
#include "loadtest/process_usage.h"
#include "loadtest_config.pb.h"
#include "loadtest_report.pb.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "topic_recorder.h"
#include "util/child_process.h"
#include "util/progress_bar.h"

namespace roadcast::loadtest {

struct LoadTestEnvironment {
  int domain = 0;
  std::string dds_profile;                                // every process's
  std::string qos_profile;                                // every process's endpoint QoS profiles
  dds::ParticipantSecurity security;                      // every process's: each its own identity of this keystore
  core::TopicNaming naming = core::TopicNaming::kNative;  // every process's
  std::string service_dir;                                // where roadcast-graph, ... are
  std::string replay_path;
  std::string self_path;  // this program, for the probe publisher
  std::string log_dir;
  bool use_running = false;
  config::LoadTestConfig config;
};

class LoadCaseRunner {
 public:
  explicit LoadCaseRunner(const LoadTestEnvironment& env);
  ~LoadCaseRunner();

  report::LoadCase run(const LoadCaseSpec& spec, std::size_t index, std::size_t total, util::ProgressBar& progress);
  // The methods the services named on rc/status (empty before any case ran).
  std::string method_of(const std::string& service) const;

 private:
  struct Arrivals;
  struct Process {
    std::string name;  // service name, #k for the k-th worker of a kind
    pid_t pid;
    std::unique_ptr<util::ChildProcess> child;  // null when it was already running
  };

  struct UsageAt {
    ProcessUsage usage;
    std::int64_t at_ns = 0;
  };
  // One case as it runs: what it started, what it read of them, and how it went.
  struct CaseRun {
    std::shared_ptr<Arrivals> arrivals;
    std::vector<Process> processes;
    std::unique_ptr<util::ChildProcess> replay;
    unsigned workers = 0;                      // trajectory processes
    std::map<pid_t, UsageAt> at_warm, at_end;  // at_end: the last reading while it was alive
    bool completed = false;                    // up, replayed and scored
    std::string note;                          // why not, and anything odd
  };

  // The steps of run(), in order.
  CaseRun begin_case(const LoadCaseSpec& spec, std::size_t index, report::LoadCase& out);
  void replay_and_watch(CaseRun& run, const LoadCaseSpec& spec, std::size_t index, std::size_t total, util::ProgressBar& progress);
  void drain(const Arrivals& arrivals) const;
  void score_topics(CaseRun& run, bool from_stamp, std::size_t index, report::LoadCase& out) const;
  void score_services(const CaseRun& run, report::LoadCase& out) const;
  void end_case(CaseRun& run);

  std::vector<Process> start_services(const LoadCaseSpec& spec, std::size_t index, std::string& note);
  bool wait_for_services(unsigned trajectory_workers, std::size_t processes, std::string& note);
  // --domain, --dds-profile, --qos-profile, --log-level warn and, when secured, --keystore: what every child runs on
  // (each its own identity).
  std::vector<std::string> child_common_args() const;
  std::vector<std::string> replay_args(const LoadCaseSpec& spec, unsigned trajectory_workers, const std::string& prefix) const;
  std::vector<report::FloorHop> measure_floor(const report::LoadCase& c, std::size_t index);
  std::map<pid_t, ::roadcast_msgs::msg::ServiceStatus> statuses() const;

  LoadTestEnvironment env_;
  dds::DdsParticipant participant_;
  mutable std::mutex mutex_;
  std::shared_ptr<Arrivals> current_;                                  // the running case's records
  std::map<std::string, ::roadcast_msgs::msg::ServiceStatus> status_;  // latest per instance
  std::map<std::size_t, std::vector<double>> probe_ms_;                // floor latencies by payload size
  bool probing_ = false;
  std::int64_t probe_start_ns_ = 0;
  std::unique_ptr<TopicRecorder<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType>> agents_;
  std::unique_ptr<TopicRecorder<::roadcast_msgs::msg::TrafficGraph, ::roadcast_msgs::msg::TrafficGraphPubSubType>> graph_;
  std::unique_ptr<TopicRecorder<::roadcast_msgs::msg::TrajectoryForecast, ::roadcast_msgs::msg::TrajectoryForecastPubSubType>> trajectory_;
  std::unique_ptr<TopicRecorder<::roadcast_msgs::msg::SpectrumForecast, ::roadcast_msgs::msg::SpectrumForecastPubSubType>> spectrum_;
  std::unique_ptr<TopicRecorder<::roadcast_msgs::msg::BehaviorForecast, ::roadcast_msgs::msg::BehaviorForecastPubSubType>> behavior_;
  std::unique_ptr<TopicRecorder<::roadcast_msgs::msg::ServiceStatus, ::roadcast_msgs::msg::ServiceStatusPubSubType>> status_reader_;
  std::unique_ptr<TopicRecorder<::roadcast_msgs::msg::LoadProbe, ::roadcast_msgs::msg::LoadProbePubSubType>> probes_;
};

}  // namespace roadcast::loadtest
