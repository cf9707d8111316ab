#include <cstdlib>
#include <cstring>

#include <sys/resource.h>

#include <gtest/gtest.h>

#include "runtime/resident_heap.h"

namespace roadcast::runtime {
namespace {

long minor_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Allocates n bytes, writes every page and frees them; the compiler must keep all three.
void touch_and_free(std::size_t n) {
  auto* p = static_cast<unsigned char*>(std::malloc(n));
  ASSERT_NE(p, nullptr);
  std::memset(p, 1, n);
  asm volatile("" : : "g"(p) : "memory");
  std::free(p);
}

TEST(ResidentHeap, ABlockFreedAndAllocatedAgainCostsNoPageFaults) {
#if !defined(__GLIBC__)
  GTEST_SKIP() << "the heap's thresholds are glibc's";
#endif
  if (std::getenv("MALLOC_TRIM_THRESHOLD_") != nullptr || std::getenv("MALLOC_MMAP_THRESHOLD_") != nullptr) {
    GTEST_SKIP() << "MALLOC_TRIM_THRESHOLD_ or MALLOC_MMAP_THRESHOLD_ is set: the environment chooses the thresholds";
  }
  const ResidentHeap heap = keep_heap_resident();
  EXPECT_FALSE(heap.from_environment);
  EXPECT_EQ(heap.trim_threshold_bytes, kTrimThreshold_bytes);
  EXPECT_EQ(heap.mmap_threshold_bytes, kMmapThreshold_bytes);
  // 8 MiB, a frame's forecasts several times over: with glibc's defaults the first comes from a
  // fresh mmap and goes back at once, and the second is faulted in page by page (2,048 pages).
  constexpr std::size_t kBlock_bytes = 8UL << 20;
  touch_and_free(kBlock_bytes);
  const long before = minor_faults();
  touch_and_free(kBlock_bytes);
  EXPECT_LT(minor_faults() - before, 64) << "the freed block's pages went back to the kernel";
}

TEST(ResidentHeap, TheEnvironmentsThresholdsAreLeftAlone) {
  ASSERT_EQ(setenv("MALLOC_TRIM_THRESHOLD_", "1048576", 1), 0);
  const ResidentHeap heap = keep_heap_resident();
  unsetenv("MALLOC_TRIM_THRESHOLD_");
#if defined(__GLIBC__)
  EXPECT_TRUE(heap.from_environment);
  EXPECT_EQ(heap.trim_threshold_bytes, 0U);
  EXPECT_NE(heap.describe().find("MALLOC_TRIM_THRESHOLD_"), std::string::npos);
#endif
}

}  // namespace
}  // namespace roadcast::runtime
