// The instruction set the programs were compiled for: what a speed figure was measured with.
#pragma once

#include <string>

namespace roadcast::runtime {

// "-march=x86-64-v3", "-march=native", ... or "the compiler's default" (ROADCAST_TARGET_ARCH).
std::string build_target();

}  // namespace roadcast::runtime
