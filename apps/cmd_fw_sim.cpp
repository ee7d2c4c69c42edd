// `robocop fw-sim`: run a firmware ELF under simavr on a pseudo-terminal.
//
//   robocop fw-sim PATH.elf --pty [--seconds S] [--sensors A,B,C,D,E]
//
// Prints the terminal's path on its first line, then runs the AVR in step
// with the wall clock (1 ms slices) until interrupted (Ctrl-C) or --seconds
// have passed. Any serial tool can open the path: picocom, socat, or
// `robocop serial --port PATH console`. --sensors sets the five line-sensor
// ADC inputs (0..1023) of the robot firmware. A missing or invalid ELF exits 2.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/commands.h"
#include "common/errors.h"
#include "common/line_sensors.h"
#include "fil/avr_sim.h"
#include "fil/pty_bridge.h"
#include "fil/robot_pins.h"

namespace robocop::cli {

namespace {

struct FwSimArgs {
  std::string elf;
  bool pty = false;
  double seconds = 0.0;
  std::string sensors;
};

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

std::vector<unsigned> parse_sensors(const std::string& s) {
  std::vector<unsigned> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    unsigned long x = 0;
    try {
      x = std::stoul(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || item.empty() || x > kLineSensorMax) {
      throw InputError("--sensors: '" + item + "' is not an integer in 0..1023");
    }
    v.push_back(static_cast<unsigned>(x));
  }
  if (v.size() != static_cast<std::size_t>(kLineSensorCount)) {
    throw InputError("--sensors: expected 5 comma-separated readings, got " + std::to_string(v.size()));
  }
  return v;
}

void run_fw_sim(const FwSimArgs& a) {
  if (!a.pty) throw InputError("fw-sim: only --pty mode exists; add --pty");
  if (a.seconds < 0) throw InputError("--seconds: must be >= 0 (0 = until interrupted)");
  fil::AvrSim avr(a.elf);
  if (!a.sensors.empty()) {
    const auto v = parse_sensors(a.sensors);
    for (int i = 0; i < kLineSensorCount; ++i) {
      avr.set_adc_mv(fil::kFirstLineSensorAdc + i, (v[static_cast<std::size_t>(i)] * avr.avcc_mv() + 1022u) / 1023u);
    }
  }
  fil::PtyBridge pty;
  std::printf("%s\n", pty.slave_path().c_str());
  std::fflush(stdout);
  std::fprintf(stderr, "fw-sim: %s (%s, %u Hz) on %s; Ctrl-C stops\n", a.elf.c_str(), avr.mcu().c_str(),
               avr.frequency_hz(), pty.slave_path().c_str());
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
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

}  // namespace

void add_fw_sim_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<FwSimArgs>();
  CLI::App* cmd = root.add_subcommand(
      "fw-sim",
      "Run an AVR firmware ELF under simavr on a pseudo-terminal (docs/firmware.md).\n"
      "  robocop fw-sim build/firmware/examples/usart_sample_atmega16.elf --pty\n"
      "      prints e.g. /dev/pts/7; then: robocop serial --port /dev/pts/7 send 1\n"
      "  robocop fw-sim build/firmware/robocop_fw_atmega16.elf --pty --sensors 0,0,900,0,0\n"
      "      then: robocop serial --port /dev/pts/7 ping");
  cmd->add_option("ELF", args->elf, "Firmware ELF built with the simavr .mmcu section")->required();
  cmd->add_flag("--pty", args->pty, "Serve the firmware's USART on a new pseudo-terminal (path on line 1)");
  cmd->add_option("--seconds", args->seconds, "Stop after this many seconds (default: until Ctrl-C)");
  cmd->add_option("--sensors", args->sensors, "Five line-sensor readings 0..1023 for ADC0..ADC4, e.g. 0,0,900,0,0");
  cmd->callback([args, &exit_code] {
    run_fw_sim(*args);
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_fw_sim_command);

}  // namespace robocop::cli
