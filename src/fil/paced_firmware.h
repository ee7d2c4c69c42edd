// The robot firmware under simavr as a robot on a serial cable: its USART on
// a pseudo-terminal, its clock paced to the wall clock, so that a host
// program (`robocop run`, `robocop serial`) drives it exactly as it drives a
// board on /dev/ttyUSB0.
//
// run_to(t) runs the AVR up to simulated time t (seconds since start()) in
// slices of slice_s, moving the pty's bytes both ways after each slice and
// sleeping so that simulated time never runs ahead of the wall clock; on a
// loaded machine it may fall behind, and catches up without sleeping. A
// host's frame is therefore answered within about two slices, as a board at
// 115200 bit/s answers within about a millisecond. The outputs (each motor's
// signed duty, trigger edges) and the line-sensor inputs are those of
// robot_outputs.h.
// Faults, for tests of the host: restart_firmware() replaces the AVR by a
// fresh one from the same ELF, as a reset or brown-out does (RAM, counters
// and the failsafe start over; the pty and the sensor inputs stay);
// drop_pty() closes the pseudo-terminal, so every client sees a hang-up, as
// an unplugged USB adapter does; reopen_pty() opens a new one (pty_path()
// tells where: it may differ).
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "common/line_sensors.h"
#include "fil/avr_sim.h"
#include "fil/pty_bridge.h"

namespace robocop::fil {

class PacedFirmware {
public:
  // InputError for a missing or non-AVR ELF, or one built for another MCU.
  explicit PacedFirmware(const std::string& elf_path, double slice_s = 1e-3);

  const std::string& pty_path() const;  // "" while dropped
  // Sets the wall-clock origin to now (run_to() calls it if nobody did).
  void start();
  void run_to(double t_s);
  double now_s() const { return now_s_; }
  // How far simulated time was behind the wall clock when run_to() last
  // returned [s] (0 when on time): the pacing's lag under load.
  double lag_s() const { return lag_s_; }

  void set_line_sensors(const LineSensorReadings& analog);
  double left_duty() const;
  double right_duty() const;
  int shots() const { return shots_; }
  // Trigger edges since the previous call.
  int take_shots();

  void restart_firmware();
  void drop_pty();
  void reopen_pty();
  int restarts() const { return restarts_; }
  AvrSim& avr() { return *avr_; }

private:
  void boot();

  std::string elf_;
  double slice_s_;
  std::unique_ptr<AvrSim> avr_;
  std::unique_ptr<PtyBridge> pty_;
  double avr_origin_s_ = 0.0;  // time at which the present AVR booted
  double now_s_ = 0.0;
  double lag_s_ = 0.0;
  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
  LineSensorReadings sensors_{};
  int pending_shots_ = 0, shots_ = 0, restarts_ = 0;
};

}  // namespace robocop::fil
