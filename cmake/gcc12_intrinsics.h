// Included first in every file by a GCC 12 build on x86-64 (CMakeLists.txt). Two false alarms
// point into GCC 12's own intrinsics headers once Eigen's vector code is inlined: its AVX-512
// intrinsics read a deliberately undefined placeholder (-Wmaybe-uninitialized, GCC bug 105593,
// fixed in GCC 13), and Eigen's 4-double packet loads on branches that run only for vectors of
// four or more are flagged on 2-vectors (-Warray-bounds). Diagnostics are classified by the line
// they point at, so ignoring the two around these headers' own lines silences those and nothing
// in any other file.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Warray-bounds"
#include <immintrin.h>
#pragma GCC diagnostic pop
