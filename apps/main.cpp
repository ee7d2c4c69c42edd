// Entry point of the `robocop` executable: builds the subcommand tree and maps
// errors to exit codes (0 ok, 1 runtime failure, 2 bad input / usage).
#include <algorithm>
#include <cstdio>
#include <exception>

#include "apps/commands.h"
#include "common/errors.h"

int main(int argc, char** argv) {
  CLI::App app{
      "robocop — software stack and simulator for an autonomous law-enforcer robot.\n"
      "A differential-drive robot follows a line from room to room in the dark, shoots or\n"
      "tackles criminals (red cylinders) and never harms hostages (green cylinders).",
      "robocop"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "robocop 0.1.0");
  int exit_code = 0;
  auto commands = robocop::cli::command_registry();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.key < b.key; });
  for (const auto& c : commands) c.add(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const robocop::InputError& e) {
    std::fprintf(stderr, "robocop: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robocop: failure: %s\n", e.what());
    return 1;
  }
  return exit_code;
}
