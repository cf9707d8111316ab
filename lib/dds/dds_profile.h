// Loading the DDS XML profile every RoadCast program runs with. Fast DDS only logs a bad profile
// and falls back to defaults that multicast out of the network interface; here a missing or
// unparsable profile is an error that stops the program.
#pragma once

#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace roadcast::dds {

// The participant profile every RoadCast profile file defines.
inline constexpr const char* kParticipantProfile = "roadcast_participant";
// The one a program run with a keystore takes, from a secure profile file (it names the security
// plugins): a name of its own, so that one process can hold a plain and a secured participant
// (the load test measures both in one run) and one file can define both.
inline constexpr const char* kSecureParticipantProfile = "roadcast_secure_participant";
inline const char* participant_profile(bool secure) { return secure ? kSecureParticipantProfile : kParticipantProfile; }

// ROADCAST_DDS_PROFILE from the environment when set, else the loopback-only profile installed
// beside the program (runtime::data_file: dds/roadcast-loopback.xml, or with a keystore (`secure`)
// its secured form dds/roadcast-secure-loopback.xml; deploy/dds/ in the source tree).
std::string default_dds_profile_path(bool secure = false);

// Who a participant is under DDS Security: an identity of a keystore (roadcast-keystore). An empty
// keystore: unsecured.
struct ParticipantSecurity {
  std::string keystore;
  std::string identity;
  bool enabled() const { return !keystore.empty(); }
};

// The participant QoS of participant_profile(secure) in the file. Throws std::runtime_error when
// the file is absent or does not parse, and when the process already loaded another profile file
// for it (Fast DDS would keep the first); runtime::ConfigError when the profile is not of its kind: a
// secure profile run without a keystore, a plain one run with one, or a secure one that names other
// plugins or credential files of its own (security::check_secure_profile).
eprosima::fastdds::dds::DomainParticipantQos load_dds_profile(const std::string& path, bool secure = false);
// The same without the once-per-process guard: Fast DDS parses `path` and its participant profile
// is looked up and checked (the fuzz target runs this, forgetting the profiles between inputs).
eprosima::fastdds::dds::DomainParticipantQos load_dds_profile_file(const std::string& path, bool secure = false);

}  // namespace roadcast::dds
