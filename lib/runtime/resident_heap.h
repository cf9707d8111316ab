// A heap that keeps what it has once had. glibc hands freed memory at the top of the heap back to
// the kernel once 128 KB are free there, and serves large blocks (a frame's 1.4 MB forecast, its
// serialized sample) with fresh mmaps; either way the next frame touches pages the kernel must
// fault in again, which on a virtual machine costs microseconds a page. Measured on this machine
// (bench_forecast, the trajectory stage at 270 synthetic agents after other benchmarks had shaped
// the heap): 5.96 ms a frame with glibc's defaults, 1.08 ms with the heap kept; stream 1's own
// allocations took 3.8 of its 5.1 ms. A service's memory is bounded by its config (sources, agents
// per source, history), so it keeps its peak rather than returning and re-faulting it every frame,
// as real-time programs do.
#pragma once

#include <cstddef>
#include <string>

namespace roadcast::runtime {

struct ResidentHeap {
  std::size_t trim_threshold_bytes = 0;  // free space at the top of a heap kept up to this
  std::size_t mmap_threshold_bytes = 0;  // blocks below this come from the heap, not fresh mmaps
  bool from_environment = false;         // glibc's MALLOC_TRIM_THRESHOLD_ / MALLOC_MMAP_THRESHOLD_ set: left alone
  std::string describe() const;
};

// Sets glibc's trim and mmap thresholds for this process to kTrimThreshold_bytes and
// kMmapThreshold_bytes (so they no longer move with what was last freed), unless the environment
// sets either, which a deployment uses to choose its own. Elsewhere than glibc it does nothing.
// Throws std::runtime_error if glibc refuses a value.
ResidentHeap keep_heap_resident();

inline constexpr std::size_t kTrimThreshold_bytes = 64UL << 20;
inline constexpr std::size_t kMmapThreshold_bytes = 32UL << 20;  // glibc's largest on 64-bit

}  // namespace roadcast::runtime
