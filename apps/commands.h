// The `robocop` command line: one file per subcommand, each registering itself.
//
// A subcommand file defines `void add_xxx(CLI::App& root, int& exit_code)` and
// registers it with ROBOCOP_COMMAND(add_xxx) at namespace scope; main() adds
// every registered subcommand in name order. A callback does the work and
// stores the process exit code in `exit_code`: 0 success, 1 runtime failure,
// 2 bad input or usage. Callbacks report bad input by throwing
// robocop::InputError; main() turns it into exit code 2.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace robocop::cli {

using CommandAdder = void (*)(CLI::App& root, int& exit_code);

struct RegisteredCommand {
  std::string key;
  CommandAdder add;
};

inline std::vector<RegisteredCommand>& command_registry() {
  static std::vector<RegisteredCommand> registry;
  return registry;
}

struct CommandRegistrar {
  CommandRegistrar(const char* key, CommandAdder add) { command_registry().push_back({key, add}); }
};

}  // namespace robocop::cli

#define ROBOCOP_COMMAND(fn) \
  static const ::robocop::cli::CommandRegistrar robocop_registrar_##fn{#fn, &fn}
