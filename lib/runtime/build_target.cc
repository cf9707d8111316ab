#include "runtime/build_target.h"

namespace roadcast::runtime {

std::string build_target() {
  const std::string arch = ROADCAST_TARGET_ARCH_NAME;
  return arch.empty() ? "the compiler's default" : "-march=" + arch;
}

}  // namespace roadcast::runtime
