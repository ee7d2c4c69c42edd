// Checks every flag of the command line gets before any work starts, so that
// values CLI11 would take silently are bad input (exit 2) with a message
// naming the flag:
//  - `nan`, `inf`, `infinity` (any case, any sign) given to any option: no
//    robocop option takes a non-finite number;
//  - seeds: decimal digits only, 0 .. 2^64-1 (CLI11 would wrap "-1" and clamp
//    "18446744073709551616" to the same seed).
#pragma once

#include <CLI/CLI.hpp>

namespace robocop::cli {

// A validator for seed options: a decimal integer in [0, 2^64 - 1].
const CLI::Validator& u64_decimal();

// Adds the non-finite check to every option of `app` and of its subcommands.
void forbid_non_finite(CLI::App& app);

}  // namespace robocop::cli
