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

// ROBOCOP_AVX2_PATH: defined where a loop may also be written with the AVX2
// intrinsics (GCC or Clang on x86-64), in a function marked ROBOCOP_AVX2 and
// called only when cpu_has_avx2(); such a loop must give the plain loop's
// results bit for bit (no FMA), and a test checks that it does.
#if defined(__GNUC__) && defined(__x86_64__)
#define ROBOCOP_AVX2_PATH 1
#define ROBOCOP_AVX2 __attribute__((target("avx2")))
namespace robocop {
inline bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
}  // namespace robocop
#endif
