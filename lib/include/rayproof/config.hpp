// rayproof/config.hpp — version and the only place where RAYPROOF_* macros are defined.
//
// rayproof is header-only C++17 and depends on GLM alone. Nothing here changes numerics:
// the macros below only steer inlining and branch layout.
#pragma once

#define RAYPROOF_VERSION_MAJOR 0
#define RAYPROOF_VERSION_MINOR 1
#define RAYPROOF_VERSION_PATCH 0

#if defined(__GNUC__) || defined(__clang__)
#define RAYPROOF_INLINE inline __attribute__((always_inline))
#define RAYPROOF_NOINLINE __attribute__((noinline))
#define RAYPROOF_LIKELY(x) __builtin_expect(!!(x), 1)
#define RAYPROOF_UNLIKELY(x) __builtin_expect(!!(x), 0)
#elif defined(_MSC_VER)
#define RAYPROOF_INLINE __forceinline
#define RAYPROOF_NOINLINE __declspec(noinline)
#define RAYPROOF_LIKELY(x) (x)
#define RAYPROOF_UNLIKELY(x) (x)
#else
#define RAYPROOF_INLINE inline
#define RAYPROOF_NOINLINE
#define RAYPROOF_LIKELY(x) (x)
#define RAYPROOF_UNLIKELY(x) (x)
#endif

// RAYPROOF_FP_BARRIER(x): x is materialised in a register of its own type; the compiler may not
// reason through it. Used where a value is narrowed (double -> float) and then widened again to
// measure the rounding: GCC 12.2's SLP vectoriser at -O2 drops such double(float(x)) round trips
// (reproducer in lib/tests/test_regressions.cpp), which would lose the rounding error from a
// certified bound.
#if defined(__GNUC__) || defined(__clang__)
#define RAYPROOF_FP_BARRIER(x) __asm__("" : "+x"(x))
#else
#define RAYPROOF_FP_BARRIER(x) ((void)0)
#endif

// The error bounds in rayproof assume IEEE 754 binary32/binary64 with round-to-nearest and
// gradual underflow. Flush-to-zero / denormals-are-zero modes (e.g. -ffast-math, or MXCSR
// FTZ/DAZ set by a host such as Embree) void the bounds: the certified methods then remain
// conservative only for inputs whose intermediate values stay normal.
#if defined(__FAST_MATH__)
#error "rayproof's error bounds require IEEE arithmetic; do not compile with -ffast-math"
#endif
