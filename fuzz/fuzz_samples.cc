// One topic's samples, as a broken or hostile writer could send them, through the services'
// steps. CMake builds it once per topic: ROADCAST_FUZZ_SAMPLE is the type (AgentFrame,
// TrafficGraph, TrajectoryForecast, SpectrumForecast; TrackedObjects), ROADCAST_FUZZ_PACKAGE its
// message package (roadcast_msgs unless given; autoware_perception_msgs), ROADCAST_FUZZ_ENTRY the
// pipeline's entry for it.
#include "fuzz_samples.h"
#include "roadcast_dds/autoware_perceptionPubSubTypes.h"
#include "roadcast_dds/roadcastPubSubTypes.h"

#ifndef ROADCAST_FUZZ_PACKAGE
#define ROADCAST_FUZZ_PACKAGE roadcast_msgs
#endif

#define ROADCAST_FUZZ_PASTE(a, b) a##b
#define ROADCAST_FUZZ_PUBSUB(type) ROADCAST_FUZZ_PASTE(type, PubSubType)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using Sample = ::ROADCAST_FUZZ_PACKAGE::msg::ROADCAST_FUZZ_SAMPLE;
  return roadcast::fuzz::run_samples<Sample, ::ROADCAST_FUZZ_PACKAGE::msg::ROADCAST_FUZZ_PUBSUB(ROADCAST_FUZZ_SAMPLE)>(
      data, size, [](roadcast::fuzz::Pipeline& p, const Sample& s) { p.ROADCAST_FUZZ_ENTRY(s); });
}
