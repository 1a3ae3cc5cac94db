#pragma once
// TRAVKIT_MULTIVERSION before a hot, vectorisable function compiles it twice,
// for AVX2 and for the baseline of the target (SSE2 on x86-64), and picks
// one when the program starts, from what the CPU offers. The binary stays
// portable (no -march flag anywhere), while a CPU with AVX2 runs 8 floats a
// step instead of 4.
//
// Only GCC on x86-64 Linux (ifunc): clang 14 emits a resolver per
// translation unit for inline functions and fails to link, and other targets
// have one vector width (NEON on aarch64). Define TRAVKIT_NO_MULTIVERSION to
// build the baseline only.
#if !defined(TRAVKIT_NO_MULTIVERSION) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    defined(__linux__)
#define TRAVKIT_MULTIVERSION __attribute__((target_clones("avx2", "default")))
#else
#define TRAVKIT_MULTIVERSION
#endif
