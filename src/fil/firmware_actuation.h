// Firmware in the loop: sim::Actuation backed by the real robot firmware ELF
// running in-process under libsimavr, in step with simulated time.
//
// command() runs the AVR up to the command's time and sends it through an
// io::LinkRobot over the simulated USART (the same code that talks to a real
// robot); waiting for the ACK advances the AVR, so the firmware's latency is
// part of the run. advance() sets the five ADC inputs from the analog line
// sensor readings, runs the AVR to t, and returns each motor's signed duty
// as its pins drive it (robot_outputs.h), plus a fire edge when the trigger
// pin rose since the previous advance(). It then reads
// the sensors back through the protocol (reported_sensors()) and sends a
// heartbeat when due. The AVR clock may run a few milliseconds ahead of t
// (the last round trip); it never runs behind. Same ELF, same calls: same
// outputs, bit for bit.
#pragma once

#include <memory>
#include <string>

#include "fil/avr_sim.h"
#include "fil/simavr_link.h"
#include "io/link_robot.h"
#include "sim/actuation.h"

namespace robocop::fil {

class FirmwareActuation final : public sim::Actuation {
public:
  explicit FirmwareActuation(const std::string& elf_path, io::LinkConfig link = {});

  void command(const robot::Command& cmd, double t_s) override;
  sim::ActuatorOutputs advance(double t_s, const LineSensorReadings& analog) override;
  LineSensorReadings reported_sensors() const override { return sensors_; }
  std::string name() const override { return name_; }

  // Fault injection: while severed, nothing is sent to the firmware (no
  // commands, heartbeats or sensor reads), as if the cable were cut.
  void sever_link(bool severed) { severed_ = severed; }

  AvrSim& avr() { return avr_; }
  io::LinkRobot& robot() { return robot_; }
  // Signed duty of each motor as last measured.
  double left_duty() const { return out_.left; }
  double right_duty() const { return out_.right; }
  int shots() const { return shots_; }

private:
  std::string name_;
  AvrSim avr_;
  SimavrLink link_;
  io::LinkRobot robot_;
  int pending_fire_ = 0;
  int shots_ = 0;
  bool severed_ = false;
  sim::ActuatorOutputs out_;
  LineSensorReadings sensors_{};
};

// The factory the simulator uses for `robocop sim --firmware PATH.elf`.
// Throws InputError when the file is missing or not an AVR ELF with a simavr
// .mmcu section.
std::unique_ptr<sim::Actuation> make_firmware_actuation(const std::string& elf_path);

}  // namespace robocop::fil
