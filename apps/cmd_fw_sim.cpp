// `robocop fw-sim`: run a firmware ELF under simavr on a pseudo-terminal.
//
//   robocop fw-sim PATH.elf --pty [--seconds S] [--sensors A,B,C,D,E]
//   robocop fw-sim ROBOT.elf --pty --world ARENA|default [--camera-stream PORT]
//                  [--robot-out FILE] [--seconds S] [--noise-seed N] [--json]
//
// Prints the terminal's path on its first line, then runs the AVR in step
// with the wall clock (1 ms slices) until interrupted (Ctrl-C, SIGTERM) or
// --seconds have passed. Any serial tool can open the path: picocom, socat,
// or `robocop serial --port PATH console`. --sensors sets the five
// line-sensor ADC inputs (0..1023) of the robot firmware.
// With --world the firmware drives the simulated robot in that arena
// (fil/world_on_pty.h): the second line is the URL of the robot's camera
// (MJPEG over HTTP on 127.0.0.1), the world starts when the first camera
// client connects, and at the end (the simulation's, --seconds, or a
// signal) the score is printed as `robocop sim` prints it. A missing or
// invalid ELF or arena exits 2.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "apps/commands.h"
#include "apps/output_paths.h"
#include "apps/sensor_option.h"
#include "apps/sim_report.h"
#include "common/errors.h"
#include "config/robot_file.h"
#include "fil/avr_sim.h"
#include "fil/pty_bridge.h"
#include "fil/robot_outputs.h"
#include "fil/world_on_pty.h"
#include "sim/arena_generator.h"
#include "sim/arena_yaml.h"

namespace robocop::cli {

namespace {

struct FwSimArgs {
  std::string elf;
  bool pty = false;
  double seconds = 0.0;
  std::string sensors;
  std::string world;
  int camera_port = 0;
  int jpeg_quality = fil::WorldOnPtyOptions{}.jpeg_quality;
  std::string robot_out;
  std::uint64_t noise_seed = 0;
  bool json = false;
};

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

void catch_signals() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

void run_bare(const FwSimArgs& a) {
  fil::AvrSim avr(a.elf);
  if (!a.sensors.empty()) fil::set_line_sensor_adc(avr, parse_sensors(a.sensors));
  fil::PtyBridge pty;
  std::printf("%s\n", pty.slave_path().c_str());
  std::fflush(stdout);
  std::fprintf(stderr, "fw-sim: %s (%s, %u Hz) on %s; Ctrl-C stops\n", a.elf.c_str(), avr.mcu().c_str(),
               avr.frequency_hz(), pty.slave_path().c_str());
  catch_signals();
  const auto start = std::chrono::steady_clock::now();
  double t = 0.0;
  while (!g_stop && (a.seconds <= 0.0 || t < a.seconds)) {
    t += 0.001;
    avr.run_until_s(t);
    pty.pump(avr);
    std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                              std::chrono::duration<double>(t)));
  }
  std::fprintf(stderr, "fw-sim: stopped at %.3f s simulated\n", avr.now_s());
}

void run_world(const FwSimArgs& a) {
  if (!a.sensors.empty()) throw InputError("--sensors: with --world the arena's line feeds the sensors");
  if (!a.robot_out.empty()) require_writable_target(a.robot_out, "robot file");
  const bool builtin = a.world == "default";
  const sim::Arena arena = builtin ? sim::default_arena() : sim::load_arena_file(a.world);
  const std::string desc = builtin ? "built-in default arena" : a.world;
  fil::WorldOnPtyOptions options;
  options.camera_port = a.camera_port;
  options.jpeg_quality = a.jpeg_quality;
  options.seconds = a.seconds;
  options.noise_seed = a.noise_seed;
  fil::WorldOnPty world(arena, a.elf, options);
  if (!a.robot_out.empty()) config::save_robot_file(sim::robot_as_run(arena), a.robot_out);
  std::printf("%s\n%s\n", world.pty_path().c_str(), world.url().c_str());
  std::fflush(stdout);
  std::fprintf(stderr,
               "fw-sim: %s drives the robot in the %s; serial %s, camera %s; the world starts when a camera "
               "client connects; Ctrl-C stops\n",
               a.elf.c_str(), desc.c_str(), world.pty_path().c_str(), world.url().c_str());
  catch_signals();
  const auto wall0 = std::chrono::steady_clock::now();
  world.run([] { return g_stop != 0; });
  sim::RunResult result = world.result();
  std::vector<double> lags = world.lags_s();
  if (!lags.empty()) {
    std::sort(lags.begin(), lags.end());
    std::fprintf(stderr, "fw-sim: the world ran behind the wall clock by median %.1f ms, p99 %.1f ms, max %.1f ms\n",
                 lags[lags.size() / 2] * 1e3, lags[lags.size() * 99 / 100] * 1e3, lags.back() * 1e3);
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const std::string motors = "firmware " + a.elf + " on " + world.pty_path();
  if (a.json) {
    std::printf("%s\n", sim_result_json(world.simulation(), result, desc, "robocop run over the pty", motors).dump().c_str());
  } else {
    print_sim_text(arena, result, desc, "the host on the pty", motors, {});
  }
}

}  // namespace

void add_fw_sim_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<FwSimArgs>();
  CLI::App* cmd = root.add_subcommand(
      "fw-sim",
      "Run an AVR firmware ELF under simavr on a pseudo-terminal (docs/firmware.md).\n"
      "  robocop fw-sim build/firmware/examples/usart_sample_atmega16.elf --pty\n"
      "      prints e.g. /dev/pts/7; then: robocop serial --port /dev/pts/7 send 1\n"
      "  robocop fw-sim build/firmware/robocop_fw_atmega16.elf --pty --sensors 0,0,900,0,0\n"
      "      then: robocop serial --port /dev/pts/7 ping\n"
      "  robocop fw-sim build/firmware/robocop_fw_atmega16.elf --pty --world default --camera-stream 8080 \\\n"
      "                 --robot-out robot.yaml\n"
      "      prints the pty and http://127.0.0.1:8080/video.mjpg; then (docs/real_robot.md):\n"
      "      robocop run --robot robot.yaml --camera http://127.0.0.1:8080/video.mjpg --serial /dev/pts/7");
  cmd->add_option("ELF", args->elf, "Firmware ELF built with the simavr .mmcu section")->required();
  cmd->add_flag("--pty", args->pty, "Serve the firmware's USART on a new pseudo-terminal (path on line 1)")->required();
  cmd->add_option("--seconds", args->seconds, "Stop after this many (simulated) seconds (default: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--sensors", args->sensors, "Five line-sensor readings 0..1023 for ADC0..ADC4, e.g. 0,0,900,0,0");
  auto* world = cmd->add_option("--world", args->world,
                                "Arena file, or 'default' for the built-in arena: the firmware drives the simulated "
                                "robot there, paced to the wall clock, its camera served over HTTP");
  cmd->add_option("--camera-stream", args->camera_port,
                  "With --world: serve the robot's camera as MJPEG on http://127.0.0.1:PORT/video.mjpg "
                  "(0: any free port; the URL is line 2)")
      ->check(CLI::Range(0, 65535))
      ->needs(world);
  cmd->add_option("--jpeg-quality", args->jpeg_quality, "With --world: JPEG quality of the served frames, 1..100")
      ->check(CLI::Range(1, 100))
      ->capture_default_str()
      ->needs(world);
  cmd->add_option("--robot-out", args->robot_out, "With --world: write the robot as this arena runs it, for `run --robot`")
      ->needs(world);
  cmd->add_option("--noise-seed", args->noise_seed, "With --world: seed of the camera/sensor/aim noise (default: arena seed + 1)")
      ->needs(world);
  cmd->add_flag("--json", args->json, "With --world: print the result as one JSON object")->needs(world);
  cmd->callback([args, &exit_code] {
    if (args->world.empty()) run_bare(*args);
    else run_world(*args);
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_fw_sim_command);

}  // namespace robocop::cli
