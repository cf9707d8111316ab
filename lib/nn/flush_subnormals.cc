#include "nn/flush_subnormals.h"

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace roadcast::nn {
namespace {

#if defined(__SSE2__)
constexpr unsigned kFlushToZero = 1u << 15;      // MXCSR FTZ: subnormal results become 0
constexpr unsigned kDenormalsAreZero = 1u << 6;  // MXCSR DAZ: subnormal operands read as 0
std::uint64_t read_mode() { return _mm_getcsr(); }
void write_mode(std::uint64_t mode) { _mm_setcsr(static_cast<unsigned>(mode)); }
std::uint64_t flushing(std::uint64_t mode) { return mode | kFlushToZero | kDenormalsAreZero; }
#elif defined(__aarch64__)
constexpr std::uint64_t kFlushToZero = 1ull << 24;  // FPCR FZ: subnormal inputs and results become 0
std::uint64_t read_mode() { return __builtin_aarch64_get_fpcr64(); }
void write_mode(std::uint64_t mode) { __builtin_aarch64_set_fpcr64(mode); }
std::uint64_t flushing(std::uint64_t mode) { return mode | kFlushToZero; }
#else
std::uint64_t read_mode() { return 0; }
void write_mode(std::uint64_t) {}
std::uint64_t flushing(std::uint64_t mode) { return mode; }
#endif

}  // namespace

FlushSubnormals::FlushSubnormals() : saved_(read_mode()) { write_mode(flushing(saved_)); }

FlushSubnormals::~FlushSubnormals() { write_mode(saved_); }

bool FlushSubnormals::supported() {
#if defined(__SSE2__) || defined(__aarch64__)
  return true;
#else
  return false;
#endif
}

}  // namespace roadcast::nn
