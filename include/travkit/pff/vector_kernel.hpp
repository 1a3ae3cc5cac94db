#pragma once
// How PFF's vectorised loops use a wider vector unit without a CPU flag.
//
// Each loop is written once, as plain C++ the compiler vectorises, in an
// always-inlined `<name>_loop` member. TRAVKIT_PFF_VECTOR_KERNEL(name,
// (params), (args)) then defines `name(params)`, which runs that loop
// compiled for AVX2 (8 floats a step) when the CPU has it and for the
// target's baseline (SSE2 on x86-64: 4 floats) otherwise, chosen by an
// ordinary branch per call (a block of points).
//
// Both builds are ordinary inline functions with their own names, and the
// choice is made at run time, the same in every translation unit: no
// ifunc, no target_clones, nothing a macro switches per translation unit,
// so two translation units can never disagree on a definition (ODR).
// Elsewhere (aarch64 with NEON, other compilers) name() is the baseline loop.
// AVX2 has no fused multiply-add (that is FMA, not asked for), so both
// builds give bit-identical results.

#if defined(__GNUC__)
#define TRAVKIT_PFF_NOINLINE __attribute__((noinline))
#define TRAVKIT_PFF_ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define TRAVKIT_PFF_NOINLINE
#define TRAVKIT_PFF_ALWAYS_INLINE inline
#endif

#if defined(__x86_64__) && defined(__GNUC__)
#include <cstdlib>

namespace travkit::detail {
/// Asked once per process; a function-local static is one object across
/// translation units. The environment variable TRAVKIT_PFF_NO_AVX2 (any
/// value) keeps the baseline build, so tests can run it on an AVX2 machine.
inline bool cpu_has_avx2() noexcept {
  static const bool has = [] {
    if (std::getenv("TRAVKIT_PFF_NO_AVX2") != nullptr) return false;
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return has;
}
}  // namespace travkit::detail

#define TRAVKIT_PFF_VECTOR_KERNEL(name, params, args)                                        \
  __attribute__((target("avx2"), noinline)) void name##_avx2 params noexcept { name##_loop args; } \
  TRAVKIT_PFF_NOINLINE void name params noexcept {                                        \
    if (::travkit::detail::cpu_has_avx2()) {                                         \
      name##_avx2 args;                                                                   \
    } else {                                                                              \
      name##_loop args;                                                                   \
    }                                                                                     \
  }
#else
#define TRAVKIT_PFF_VECTOR_KERNEL(name, params, args) \
  TRAVKIT_PFF_NOINLINE void name params noexcept { name##_loop args; }
#endif
