// A property every input must keep: when it breaks, the fuzzer records the input as a crash.
#pragma once

#include <cstdio>
#include <cstdlib>

#define ROADCAST_FUZZ_CHECK(condition, what)                                                 \
  do {                                                                                       \
    if (!(condition)) {                                                                      \
      std::fprintf(stderr, "fuzz property broken at %s:%d: %s\n", __FILE__, __LINE__, what); \
      std::abort();                                                                          \
    }                                                                                        \
  } while (false)
