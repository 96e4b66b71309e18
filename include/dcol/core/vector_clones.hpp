#pragma once

// DCOL_VECTOR_CLONES on a hot loop's function makes GCC build it also for x86-64-v3 (AVX2) and
// x86-64-v4 (AVX-512) and pick the variant when the library loads, while the rest of the code
// stays at the baseline ISA; DCOL_NO_VECTOR_CLONES builds the baseline only. dcol builds with
// -ffp-contract=off, so no variant fuses multiply-adds: all compute the same results.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(DCOL_NO_VECTOR_CLONES)
#define DCOL_VECTOR_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#define DCOL_ALWAYS_INLINE __attribute__((always_inline))
#else
#define DCOL_VECTOR_CLONES
#define DCOL_ALWAYS_INLINE
#endif
