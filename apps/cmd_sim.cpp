// `robocop sim`: one simulated mission, scored, optionally recorded.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/controller_factory.h"
#include "apps/sim_session.h"
#include "apps/sim_report.h"
#include "common/errors.h"
#include "config/robot_file.h"
#include "sim/arena_generator.h"
#include "sim/arena_validate.h"
#include "sim/arena_yaml.h"
#include "sim/run_json.h"
#if defined(ROBOCOP_HAVE_FIL)
#include "fil/firmware_actuation.h"
#endif

namespace robocop::cli {

namespace {

struct SimArgs {
  std::string arena_file;
  std::string robot_file;
  std::optional<std::uint64_t> seed;
  std::optional<double> ambient;
  std::optional<std::uint64_t> noise_seed;
  SessionOptions session;
  bool no_video = false;
  bool json = false;
  std::string controller = "mission";
  std::string firmware;
  control::MissionSettings settings;
};

// The arena to run and its description for the report; `--robot` replaces its robot.
sim::Arena load_arena(const SimArgs& a, std::string& desc) {
  std::optional<robot::RobotDescription> robot;
  if (!a.robot_file.empty()) robot = config::load_robot_file(a.robot_file);
  sim::Arena arena;
  if (!a.arena_file.empty()) {
    arena = sim::load_arena_file(a.arena_file, robot ? &*robot : nullptr);
    desc = a.arena_file;
  } else if (a.seed) {
    arena = sim::generate_arena(*a.seed);
    desc = "generated from seed " + std::to_string(*a.seed);
  } else {
    arena = sim::default_arena();
    desc = "built-in default arena";
  }
  if (a.ambient) {
    if (!(*a.ambient >= 0.0 && *a.ambient <= 1.0)) throw InputError("--ambient: expected 0..1");
    arena.lighting.ambient = *a.ambient;
  }
  if (robot) {
    arena.robot = arena.robot_base = *robot;
    if (const auto issue = sim::find_arena_issue(arena))
      throw InputError(a.robot_file + ": this robot does not fit the arena: " + issue->path + ": " + issue->message);
  }
  return arena;
}

std::unique_ptr<sim::Actuation> make_actuation(const SimArgs& a) {
  if (a.firmware.empty()) return std::make_unique<sim::DirectActuation>();
#if defined(ROBOCOP_HAVE_FIL)
  return fil::make_firmware_actuation(a.firmware);
#else
  throw InputError("--firmware: this build has no simavr support (libsimavr-dev missing at build time)");
#endif
}

void print_json(const SimArgs& a, const sim::Simulation& simulation, const sim::RunResult& result,
                const std::string& arena_desc, const std::string& motors) {
  auto j = sim_result_json(simulation, result, arena_desc, a.controller, motors);
  if (a.controller == "mission") {
    j["line"] = a.settings.line;
    j["model"] = a.settings.model;
    j["tackle"] = a.settings.tackle;
  }
  if (!a.session.record_dir.empty()) j["record_dir"] = a.session.record_dir;
  std::printf("%s\n", j.dump().c_str());
}

int run_sim(const SimArgs& a) {
  std::string arena_desc;
  const sim::Arena arena = load_arena(a, arena_desc);
  const ControllerInfo& info = controller_info(a.controller);
  SessionOptions session = a.session;
  session.video = !a.no_video;
  check_session(session);  // before the run: bad folders and a missing display are bad input
  const bool watched = !session.record_dir.empty() || session.view;
  sim::SimOptions options;
  options.seed = a.noise_seed ? *a.noise_seed : arena.seed + 1;
  options.render = info.needs_camera || watched;
  sim::Simulation simulation(arena, options);
  auto controller = make_controller(a.controller, simulation, a.settings);
  const std::unique_ptr<sim::Actuation> actuation = make_actuation(a);
  std::vector<std::string> written;
  sim::RunResult result;
  if (watched) {
    SimSession watch(simulation, *controller, session);
    result = watch.run(*actuation);
    written = watch.finish(result, {"robocop sim", arena_desc, controller_description(a.controller, a.settings), actuation->name()});
  } else {
    result = simulation.run(*controller, *actuation);
  }
  if (a.json) print_json(a, simulation, result, arena_desc, actuation->name());
  else print_sim_text(arena, result, arena_desc, a.controller, actuation->name(), written);
  // Interrupted: the recording is whole, but the run did not end by itself (the shell's 128 + signal).
  return InterruptGuard::interrupted() ? 128 + InterruptGuard::signal_number() : 0;
}

}  // namespace

void add_sim_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<SimArgs>();
  auto* cmd = root.add_subcommand("sim", "Run one simulated mission in a dark arena and score it");
  cmd->footer(
      "Without --arena or --seed the built-in default arena is used (dark, distractors on).\n"
      "Examples:\n"
      "  robocop sim --record out/            # default arena; out/report.html, video, map, logs\n"
      "  robocop sim --view                   # watch it in a window (space, s, q)\n"
      "  robocop sim --seed 42 --json         # a random arena, results as one JSON object");
  auto* arena = cmd->add_option("--arena", args->arena_file, "Arena YAML file (see docs/arena.md)")->check(CLI::ExistingFile);
  auto* seed = cmd->add_option("--seed", args->seed, "Generate a random arena from this seed instead")->check(u64_decimal());
  arena->excludes(seed);
  cmd->add_option("--robot", args->robot_file,
                  "Robot description file (docs/robot.md) to run instead of the arena's robot "
                  "(the built-in one, or the arena's robot_file with its overrides)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--ambient", args->ambient, "Override the arena's ambient light, 0 (pitch dark) .. 1 (lit)");
  cmd->add_option("--noise-seed", args->noise_seed, "Seed of the camera/sensor/aim noise (default: arena seed + 1)")->check(u64_decimal());
  cmd->add_option("--record", args->session.record_dir,
                  "Record the run into this folder: report.html (summary, map, plots, events), video.avi "
                  "(annotated frames), ticks.jsonl, events.jsonl, map.png, contact_sheet.png, frames/, result.json "
                  "(docs/recording.md)");
  cmd->add_option("--frame-every", args->session.frame_png_every,
                  "With --record: save every Nth raw camera frame as PNG in frames/ (0: none)")
      ->check(CLI::Range(0, 1000000))->capture_default_str();
  cmd->add_flag("--no-video", args->no_video, "With --record: no video.avi (faster)");
  cmd->add_flag("--view", args->session.view,
                "Show the annotated camera frames in a window as the run goes (needs a display); keys: space "
                "pauses, s saves the frame (PNG, into the record folder or here), q quits (the robot stops)");
  cmd->add_option("--view-speed", args->session.view_speed,
                  "With --view: the run's pace as a multiple of real time (0: as fast as it goes)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print the result as one JSON object");
  cmd->add_option("--controller", args->controller, controllers_help("Who drives the robot."))->capture_default_str();
  add_mission_options(*cmd, args->settings);
  cmd->add_flag("--trace", args->settings.trace,
                "Mission prints its decisions to stderr: states, scans with the criminal tracks (odometry frame), "
                "the track it engages, interlock refusals");
  cmd->add_option("--firmware", args->firmware,
                  "Run the real AVR firmware ELF under simavr between the controller and the motors "
                  "(commands over the wire protocol, PWM and pins measured, line sensors through its ADC)")
      ->check(CLI::ExistingFile);
  cmd->callback([args, &exit_code] { exit_code = run_sim(*args); });
}

ROBOCOP_COMMAND(add_sim_command);

}  // namespace robocop::cli
