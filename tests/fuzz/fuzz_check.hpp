// The harnesses' invariant check: on violation, say which and abort, so libFuzzer (or the
// replay driver) keeps the input that broke it. Active in every build type, unlike assert.
#pragma once

#include <cstdio>
#include <cstdlib>

#define AREAL_FUZZ_CHECK(condition)                                                            \
    do {                                                                                       \
        if (!(condition)) {                                                                    \
            std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #condition); \
            std::abort();                                                                      \
        }                                                                                      \
    } while (0)
