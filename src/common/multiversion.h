// ROBOCOP_MULTIVERSION: marks a hot loop that GCC builds for AVX2 as well as
// the baseline, the loader picking the best the CPU has; other compilers
// build the baseline only. The arithmetic is the same in both (no FMA), so
// results do not depend on the CPU.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define ROBOCOP_MULTIVERSION __attribute__((target_clones("avx2", "default")))
#else
#define ROBOCOP_MULTIVERSION
#endif
