#include "stalled_consumer.h"

#include <chrono>
#include <thread>

#include <spdlog/spdlog.h>

#include "dds/participant.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/stop_signal.h"

namespace roadcast::loadtest {
namespace {

template <typename T, typename PubSubType>
int subscribe_and_never_read(const StallOptions& o) {
  dds::DdsParticipant participant = o.common.participant();
  auto qos = participant.reader_qos(o.topic);
  if (o.keep_all > 0) {
    qos.history().kind = eprosima::fastdds::dds::KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_samples = o.keep_all;
    qos.resource_limits().max_instances = 1;
    qos.resource_limits().max_samples_per_instance = o.keep_all;
  }
  dds::Reader<T, PubSubType> reader(participant, o.topic, qos);
  spdlog::info("subscribed to {} and reading nothing", o.topic);
  while (!runtime::stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return 0;
}

}  // namespace

int stall(const StallOptions& o) {
  using namespace ::roadcast_msgs::msg;
  if (o.topic == core::kAgentsTopic) return subscribe_and_never_read<AgentFrame, AgentFramePubSubType>(o);
  if (o.topic == core::kGraphTopic) return subscribe_and_never_read<TrafficGraph, TrafficGraphPubSubType>(o);
  if (o.topic == core::kSpectrumForecastTopic) return subscribe_and_never_read<SpectrumForecast, SpectrumForecastPubSubType>(o);
  if (o.topic == core::kTrajectoryForecastTopic) {
    return subscribe_and_never_read<TrajectoryForecast, TrajectoryForecastPubSubType>(o);
  }
  return subscribe_and_never_read<BehaviorForecast, BehaviorForecastPubSubType>(o);
}

}  // namespace roadcast::loadtest
