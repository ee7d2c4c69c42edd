// `robocop robot`: write, check and document robot description files
// (robot.yaml, docs/robot.md).
//
//   robocop robot --default --out robot.yaml
//   robocop robot --check robot.yaml
//   robocop robot --keys
//
// Exactly one of --default, --check, --keys. Bad input (an invalid robot file,
// an output folder that does not exist) exits 2; a failure while writing
// exits 1. The output is written atomically.
#include <cstdio>
#include <string>

#include "apps/commands.h"
#include "apps/output_paths.h"
#include "apps/printable.h"
#include "common/errors.h"
#include "config/robot_file.h"

namespace robocop::cli {

namespace {

std::string summary(const robot::RobotDescription& r) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "\"%s\": wheels r %.3f m, %.3f m apart, %.2f m/s top speed; camera %dx%d, %.0f deg wide, "
                "%.2f m up, tilted %.0f deg, %.0f Hz%s; gun range %.2f m, %d rounds",
                printable(r.name).c_str(), r.wheel_radius_m, r.wheel_separation_m, r.max_wheel_speed_radps * r.wheel_radius_m,
                r.camera.width_px, r.camera.height_px, r.camera.hfov_deg, r.camera.height_m, r.camera.tilt_deg,
                r.camera.rate_hz, r.camera.stereo ? ", stereo" : "", r.shooter.range_m, r.shooter.magazine);
  return buf;
}

struct RobotArgs {
  bool make_default = false;
  bool keys = false;
  std::string check;
  std::string out;
};

}  // namespace

void add_robot_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<RobotArgs>();
  CLI::App* cmd = root.add_subcommand(
      "robot",
      "Write, check and document robot description files (format: docs/robot.md).\n"
      "  robocop robot --default --out robot.yaml     write the built-in robot, every key, to edit\n"
      "  robocop robot --check robot.yaml             validate a file: 'ok: ...' or the error, exit 2\n"
      "  robocop robot --keys                         every key with its default, range and meaning\n"
      "A robot file is used by `robocop sim --robot FILE` (and an arena's `robot_file` key).");
  auto* def = cmd->add_flag("--default", args->make_default, "Write the built-in robot's description");
  auto* check = cmd->add_option("--check", args->check, "Validate this robot file");
  auto* keys = cmd->add_flag("--keys", args->keys, "Print every key with its type, default, range and meaning (Markdown)");
  auto* out = cmd->add_option("--out", args->out, "Output file (robot YAML) for --default");
  def->excludes(check, keys);
  check->excludes(keys, out);
  keys->excludes(out);
  out->needs(def);
  cmd->callback([args, def, check, keys, &exit_code] {
    if (*def) {
      require_writable_target(args->out, "robot file");
      const robot::RobotDescription r;
      config::save_robot_file(r, args->out);
      std::printf("wrote %s: %s\n", args->out.c_str(), summary(r).c_str());
    } else if (*check) {
      std::printf("ok: %s: %s\n", args->check.c_str(), summary(config::load_robot_file(args->check)).c_str());
    } else if (*keys) {
      std::fputs(config::robot_keys_markdown().c_str(), stdout);
    } else {
      throw InputError("robot: expected one of --default, --check or --keys (see robocop robot --help)");
    }
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_robot_command);

}  // namespace robocop::cli
