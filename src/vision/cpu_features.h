// Which vector instructions this CPU runs, asked once per process.
//
// The vectorised passes (colour_lut.h, row_changes.h) are compiled with
// per-function target attributes and take their AVX2 path only when
// cpu_has_avx2() says so; elsewhere (other CPUs, other architectures) they
// fall back to the plain loops they are tested against.
#pragma once

namespace robocop::vision {

bool cpu_has_avx2();

}  // namespace robocop::vision
