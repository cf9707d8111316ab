// Loading the DDS XML profile every RoadCast program runs with. Fast DDS only logs a bad profile
// and falls back to defaults that multicast out of the network interface; here a missing or
// unparsable profile is an error that stops the program.
#pragma once

#include <string>

namespace roadcast::dds {

// The participant profile every RoadCast profile file defines.
inline constexpr const char* kParticipantProfile = "roadcast_participant";

// ROADCAST_DDS_PROFILE from the environment when set, else the loopback-only profile of this
// source tree (deploy/dds/roadcast-loopback.xml).
std::string default_dds_profile_path();

// Throws std::runtime_error when the file is absent, does not parse, or lacks kParticipantProfile,
// and when the process already loaded another profile file (Fast DDS would keep the first).
void load_dds_profile(const std::string& path);
// The same without the once-per-process guard: Fast DDS parses `path` and its participant profile
// is looked up (the fuzz target runs this, forgetting the profiles between inputs).
void load_dds_profile_file(const std::string& path);

}  // namespace roadcast::dds
