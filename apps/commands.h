// The `robocop` command line: one file per subcommand.
//
// Each add_*_command registers a CLI11 subcommand on the root app. Its callback
// does the work and stores the process exit code in `exit_code`:
// 0 success, 1 runtime failure, 2 bad input or usage. Callbacks report bad
// input by throwing robocop::InputError; main() turns it into exit code 2.
#pragma once

#include <CLI/CLI.hpp>

namespace robocop::cli {

void add_arena_command(CLI::App& root, int& exit_code);
void add_sim_command(CLI::App& root, int& exit_code);

}  // namespace robocop::cli
