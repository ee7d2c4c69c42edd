// Firmware-in-the-loop actuation, see firmware_actuation.h.
#include "fil/firmware_actuation.h"

#include <algorithm>
#include <filesystem>

#include "fil/robot_outputs.h"

namespace robocop::fil {

FirmwareActuation::FirmwareActuation(const std::string& elf_path, io::LinkConfig link)
    : name_("firmware:" + std::filesystem::path(elf_path).filename().string()),
      avr_(elf_path),
      link_(avr_),
      robot_(link_, link) {
  require_robot_mcu(avr_, elf_path);
  watch_robot_pins(avr_, [this] {
    ++pending_fire_;
    ++shots_;
  });
}

void FirmwareActuation::command(const robot::Command& cmd, double t_s) {
  avr_.run_until_s(t_s);
  if (severed_) return;
  robot_.set_wheels(std::clamp(cmd.left, -1.0, 1.0), std::clamp(cmd.right, -1.0, 1.0));
  if (cmd.fire) robot_.fire();
}

sim::ActuatorOutputs FirmwareActuation::advance(double t_s, const LineSensorReadings& analog) {
  set_line_sensor_adc(avr_, analog);
  avr_.run_until_s(t_s);
  out_.left = motor_duty(avr_, true);
  out_.right = motor_duty(avr_, false);
  out_.fire = pending_fire_ > 0;
  pending_fire_ = 0;
  if (!severed_) {
    sensors_ = robot_.read_line_sensors();
    robot_.keepalive();
  }
  return out_;
}

std::unique_ptr<sim::Actuation> make_firmware_actuation(const std::string& elf_path) {
  return std::make_unique<FirmwareActuation>(elf_path);
}

}  // namespace robocop::fil
