// Entry point of the `robocop` executable: builds the subcommand tree and maps
// errors to exit codes (0 ok, 1 runtime failure, 2 bad input / usage).
#include <algorithm>
#include <cstdio>
#include <exception>

#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/printable.h"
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
  robocop::cli::forbid_non_finite(app);
  // OpenCV's own log lines ("[ WARN:0@...]") would stand ahead of robocop's
  // messages; robocop reports what went wrong itself.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  // `robocop foo`: CLI11 would say "A subcommand is required".
  std::string known;
  bool is_known = false;
  for (const CLI::App* c : app.get_subcommands([](CLI::App*) { return true; })) {
    known += (known.empty() ? "" : ", ") + c->get_name();
    is_known = is_known || (argc > 1 && c->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !is_known) {
    std::fprintf(stderr, "robocop: error: unknown subcommand '%s', expected one of: %s\n",
                 robocop::cli::printable(argv[1]).c_str(), known.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const robocop::InputError& e) {
    std::fprintf(stderr, "robocop: error: %s\n", robocop::cli::printable(e.what()).c_str());
    return 2;
  } catch (const cv::Exception& e) {  // OpenCV's own text is long; keep its reason
    std::fprintf(stderr, "robocop: failure: OpenCV: %s\n", robocop::cli::printable(e.err).c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robocop: failure: %s\n", robocop::cli::printable(e.what()).c_str());
    return 1;
  }
  return exit_code;
}
