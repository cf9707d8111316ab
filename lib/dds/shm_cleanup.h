// Fast DDS's shared-memory transport keeps its segments and ports as files in /dev/shm; a process
// killed with SIGKILL leaves its own behind (8 MB a segment with the loopback profile). Each such
// file has a lock file beside it ("_el"/"_sl") that its owner holds with flock while it lives: a
// lock that can be taken belongs to a dead process, and its files can go. Services run this at
// start, before they join the domain. Port files that never had a lock (opened by senders only)
// are left alone, as Fast DDS's own "fastdds shm clean" leaves them: they are few, a fixed set per
// domain, and a live sender may still have them mapped.
#pragma once

#include <cstddef>
#include <string>

namespace roadcast::dds {

struct ShmCleanup {
  std::size_t segments_removed = 0;
  std::size_t ports_removed = 0;
  std::size_t in_use = 0;  // segments and ports whose owner lives
};

ShmCleanup remove_dead_shm_files(const std::string& dir = "/dev/shm");

}  // namespace roadcast::dds
