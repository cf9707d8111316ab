#include "runtime/resident_heap.h"

#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace roadcast::runtime {

std::string ResidentHeap::describe() const {
  if (from_environment) return "heap thresholds from MALLOC_TRIM_THRESHOLD_ / MALLOC_MMAP_THRESHOLD_";
  if (trim_threshold_bytes == 0) return "heap left to the C library's defaults";
  return fmt::format("heap kept resident (trim above {} MiB, mmap from {} MiB)", trim_threshold_bytes >> 20, mmap_threshold_bytes >> 20);
}

ResidentHeap keep_heap_resident() {
  ResidentHeap heap;
#if defined(__GLIBC__)
  if (std::getenv("MALLOC_TRIM_THRESHOLD_") != nullptr || std::getenv("MALLOC_MMAP_THRESHOLD_") != nullptr) {
    heap.from_environment = true;
    return heap;
  }
  if (mallopt(M_TRIM_THRESHOLD, static_cast<int>(kTrimThreshold_bytes)) != 1 ||
      mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapThreshold_bytes)) != 1) {
    throw std::runtime_error("glibc refused the heap's trim or mmap threshold");
  }
  heap.trim_threshold_bytes = kTrimThreshold_bytes;
  heap.mmap_threshold_bytes = kMmapThreshold_bytes;
#endif
  return heap;
}

}  // namespace roadcast::runtime
