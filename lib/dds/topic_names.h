// RoadCast's topic names, free of Fast DDS so that the keystore's permissions name the same
// topics the programs use (lib/dds/topics.h has their QoS).
#pragma once

namespace roadcast::dds {

inline constexpr const char* kAgentsTopic = "rc/agents";
inline constexpr const char* kGraphTopic = "rc/graph";
inline constexpr const char* kSpectrumForecastTopic = "rc/spectrum_forecast";
inline constexpr const char* kTrajectoryForecastTopic = "rc/trajectory_forecast";
inline constexpr const char* kBehaviorTopic = "rc/behavior";
inline constexpr const char* kStatusTopic = "rc/status";
// roadcast-loadtest's bare floor (LoadProbe), on the data topics' QoS.
inline constexpr const char* kLoadProbeTopic = "rc/loadtest/probe";

}  // namespace roadcast::dds
