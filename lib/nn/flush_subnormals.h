// Subnormal floats (magnitudes below about 1.2e-38) enter the LSTMs wherever a gate saturates
// (logistic of a large negative input) or a cell state decays, and every arithmetic operation on
// one costs an x86 core a microcode assist of about a hundred cycles. Measured on the trajectory
// stage at 270 synthetic agents (bench_forecast TrajectoryStageOnSyntheticTraffic): 4.95 ms a
// frame on ordinary traffic and 7.2 ms after 1 s of frames 30x too fast, against 4.41 and 4.42 ms
// with subnormals flushed; after faults_test's 5 s of such frames, 21 against 5.7 ms, for 2 to
// 3 s. Serving flushes them to zero, as real-time audio and inference code does: what they carry
// is below any output's precision, and the cost of a frame no longer depends on the values in it.
#pragma once

#include <cstdint>

namespace roadcast::nn {

// While alive, this thread's floating-point unit flushes subnormal results to zero and reads
// subnormal operands as zero (x86 MXCSR FTZ and DAZ; AArch64 FPCR FZ); the previous mode comes
// back when it ends. Elsewhere it changes nothing (supported() says which).
class FlushSubnormals {
 public:
  FlushSubnormals();
  ~FlushSubnormals();
  FlushSubnormals(const FlushSubnormals&) = delete;
  FlushSubnormals& operator=(const FlushSubnormals&) = delete;

  static bool supported();

 private:
  std::uint64_t saved_ = 0;
};

}  // namespace roadcast::nn
