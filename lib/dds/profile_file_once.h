// Fast DDS keeps the first profile of each name a process loads and ignores a later file's without
// a word, so a process runs on one file of each kind: a second, different one is refused.
#pragma once

#include <functional>
#include <string>

namespace roadcast::dds {

// Runs `load` (which parses `path` into Fast DDS) the first time this process asks for a file of
// `kind` ("DDS profile", "QoS profiles"); asking again for the same file does nothing; asking for
// another throws std::runtime_error naming both. A `load` that throws leaves the kind unclaimed.
// Thread-safe.
void load_profile_file_once(const std::string& kind, const std::string& path, const std::function<void()>& load);

}  // namespace roadcast::dds
