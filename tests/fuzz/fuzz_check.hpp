#pragma once
// An invariant of a fuzz target: on violation, print it and abort (libFuzzer saves the input).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#define LOONG_FUZZ_CHECK(cond)                                                                 \
  do {                                                                                         \
    if (!(cond)) {                                                                             \
      std::fprintf(stderr, "%s:%d: fuzz invariant violated: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                            \
    }                                                                                          \
  } while (0)
